"""Headers that do not leak (docs/architecture.md): every core header compiles alone with only
Eigen besides the standard library, and none of them pulls in PCL, FLANN, libtorch, OpenCV,
pybind11 or ROS headers. Debian installs several of those under /usr/include, so the test reads
the compiler's dependency list instead of trusting the include path."""
from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from conftest import REPO_ROOT

INCLUDE = REPO_ROOT / "include"
# Headers of the optional components: they exist to wrap their library.
WRAPPERS = {"torch_model.h": "torch", "bev_renderer.h": "opencv"}
FORBIDDEN = ("pcl", "flann", "torch", "opencv", "pybind11", "/ros/", "boost", "yaml-cpp", "nlohmann")
HEADERS = sorted(p.name for p in (INCLUDE / "ogr3mot").glob("*.h") if p.name not in WRAPPERS)


def dependencies(header: Path, tmp_path: Path, *include_dirs: str) -> list[str]:
    """Every file the compiler reads to compile `header` alone (it must compile)."""
    depfile = tmp_path / (header.name + ".d")
    flags = [f"-I{d}" for d in (str(INCLUDE), "/usr/include/eigen3", *include_dirs)]
    result = subprocess.run(["g++", "-std=c++17", "-fsyntax-only", "-x", "c++", "-MD", "-MF", str(depfile),
                             *flags, str(header)], capture_output=True, text=True)
    assert result.returncode == 0, f"{header.name} does not compile alone:\n{result.stderr}"
    return depfile.read_text().replace("\\\n", " ").split()[1:]


def leaks(files: list[str]) -> list[str]:
    return [f for f in files if any(name in f for name in FORBIDDEN)]


@pytest.mark.parametrize("header", HEADERS)
def test_core_header_compiles_alone_without_other_libraries(header, tmp_path) -> None:
    leaked = leaks(dependencies(INCLUDE / "ogr3mot" / header, tmp_path))
    assert not leaked, f"{header} includes {leaked}"


def test_the_check_sees_a_leak(tmp_path) -> None:
    # The graph builder's private frame index does include PCL: the check must say so.
    pcl = sorted(Path("/usr/include").glob("pcl-*"))[-1]
    files = dependencies(REPO_ROOT / "src" / "frame_index.h", tmp_path, str(pcl))
    assert any("pcl" in f for f in leaks(files)) and any("flann" in f for f in leaks(files))
