"""scripts/build_libtorch.sh cannot run in CI (no PyTorch sources, hours of compile): its --dry-run
plan is what is tested, so the commands a vehicle team runs are the ones reviewed here."""
import subprocess
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "build_libtorch.sh"


def plan(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", str(SCRIPT), *args], capture_output=True, text=True)


def test_cuda_plan_uses_new_abi_arch_list_and_torch_dir(tmp_path) -> None:
    result = plan("--tag", "v2.5.1", "--workdir", str(tmp_path), "--cuda-arch", "8.7;9.0",
                  "--jobs", "8", "--dry-run")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    clone = next(line for line in lines if line.startswith("git clone"))
    assert "--branch 'v2.5.1'" in clone
    configure = next(line for line in lines if " cmake -S " in f" {line}")
    assert "TORCH_CUDA_ARCH_LIST='8.7;9.0'" in configure
    assert "-D_GLIBCXX_USE_CXX11_ABI=1" in configure
    assert "-DUSE_CUDA=ON" in configure and "-DBUILD_PYTHON=OFF" in configure
    assert f"-DCMAKE_INSTALL_PREFIX='{tmp_path}/install'" in configure
    assert any(line.startswith("cmake --build") and "-j 8" in line for line in lines)
    assert lines[-1] == f"Torch_DIR='{tmp_path}/install/share/cmake/Torch' scripts/test.sh"
    assert not (tmp_path / "pytorch").exists(), "a dry run must not touch the disk"


def test_cpu_plan_from_existing_source_tree(tmp_path) -> None:
    result = plan("--source", str(tmp_path / "src"), "--prefix", str(tmp_path / "lt"), "--dry-run")
    assert result.returncode == 0, result.stderr
    assert "git clone" not in result.stdout
    assert "-DUSE_CUDA=OFF" in result.stdout
    assert f"-S '{tmp_path}/src'" in result.stdout


def test_bad_arguments_are_refused() -> None:
    assert plan("--dry-run").returncode == 2
    assert plan("--source", "a", "--tag", "v1", "--dry-run").returncode == 2
    refused = plan("--source", "/nonexistent/pytorch")
    assert refused.returncode == 2 and "not a PyTorch source tree" in refused.stderr
