"""The scripts that keep a CMake build folder under /tmp (sanitize.sh, fuzz.sh) reuse it for the
same checkout and start it afresh for another one: CI clones the repository to a new path on a
machine that may keep /tmp, and CMake refuses a cache made for another source."""
from __future__ import annotations

import subprocess
from pathlib import Path

from conftest import REPO_ROOT

HELPER = REPO_ROOT / "scripts" / "cmake_build_dir.sh"


def prepare(build: Path, source: Path) -> str:
    script = f'source "{HELPER}" && prepare_cmake_build_dir "{build}" "{source}"'
    return subprocess.run(["bash", "-c", script], check=True, capture_output=True, text=True).stdout


def configured(build: Path, source: Path) -> None:
    build.mkdir(parents=True, exist_ok=True)
    (build / "CMakeCache.txt").write_text(f"CMAKE_HOME_DIRECTORY:INTERNAL={source}\n")
    (build / "object.o").write_text("built")


def test_a_folder_from_the_same_checkout_is_kept(tmp_path) -> None:
    build, source = tmp_path / "build", tmp_path / "repo"
    configured(build, source)
    assert prepare(build, source) == ""
    assert (build / "object.o").exists()


def test_a_folder_from_another_checkout_starts_afresh(tmp_path) -> None:
    build = tmp_path / "build"
    configured(build, tmp_path / "old_clone")
    output = prepare(build, tmp_path / "new_clone")
    assert "starting it afresh" in output
    assert build.is_dir() and not any(build.iterdir())


def test_a_missing_folder_is_created(tmp_path) -> None:
    build = tmp_path / "nested" / "build"
    prepare(build, tmp_path / "repo")
    assert build.is_dir()
