#!/usr/bin/env bash
# Builds libtorch (C++ only, no Python) from a PyTorch source tree, for vehicles whose CUDA version
# or GPU architecture no packaged libtorch covers. The result is consumed by ogr3mot through
#   Torch_DIR=<install-prefix>/share/cmake/Torch scripts/test.sh      (or catkin_make -DTorch_DIR=...)
#
# Usage: scripts/build_libtorch.sh --source <pytorch-tree> | --tag <vX.Y.Z> [options]
#   --source DIR       an existing PyTorch checkout (with submodules)
#   --tag TAG          clone github.com/pytorch/pytorch at TAG (recursive) into --workdir
#   --workdir DIR      where to clone and build (default: ./libtorch-build)
#   --prefix DIR       install prefix (default: <workdir>/install)
#   --cuda-arch LIST   TORCH_CUDA_ARCH_LIST, e.g. "8.7" (Orin) or "8.6;9.0" (default: none -> CPU)
#   --cuda-home DIR    CUDA toolkit (default: $CUDA_HOME or /usr/local/cuda)
#   --jobs N           parallel compile jobs (default: nproc; PyTorch needs ~2 GB RAM per job)
#   --dry-run          print the exact commands and exit without running anything
#
# Always built with the new C++ ABI (_GLIBCXX_USE_CXX11_ABI=1), the ABI of ROS, PCL and OpenCV: a
# pre-C++11-ABI libtorch links but fails with "undefined reference to ros::init".
# This takes hours on a workstation and is not run in CI (it needs the PyTorch sources and a big
# machine); CI tests the --dry-run output only.
set -euo pipefail

source_dir=""
tag=""
workdir="$(pwd)/libtorch-build"
prefix=""
cuda_arch=""
cuda_home="${CUDA_HOME:-/usr/local/cuda}"
jobs="$(nproc)"
dry_run=0

usage() { sed -n '2,19p' "${BASH_SOURCE[0]}"; }

while [ $# -gt 0 ]; do
  case "$1" in
    --source) source_dir="$2"; shift 2 ;;
    --tag) tag="$2"; shift 2 ;;
    --workdir) workdir="$2"; shift 2 ;;
    --prefix) prefix="$2"; shift 2 ;;
    --cuda-arch) cuda_arch="$2"; shift 2 ;;
    --cuda-home) cuda_home="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "build_libtorch.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done

if [ -n "$source_dir" ] && [ -n "$tag" ]; then
  echo "build_libtorch.sh: give --source or --tag, not both" >&2
  exit 2
fi
if [ -z "$source_dir" ] && [ -z "$tag" ]; then
  echo "build_libtorch.sh: give --source <pytorch-tree> or --tag <vX.Y.Z>" >&2
  exit 2
fi
[ -n "$source_dir" ] || source_dir="${workdir}/pytorch"
[ -n "$prefix" ] || prefix="${workdir}/install"
build_dir="${workdir}/build"

use_cuda=0
[ -n "$cuda_arch" ] && use_cuda=1

commands=()
if [ -n "$tag" ]; then
  commands+=("git clone --depth 1 --branch '${tag}' --recursive --shallow-submodules https://github.com/pytorch/pytorch '${source_dir}'")
fi
commands+=("python3 -m pip install -r '${source_dir}/requirements.txt'")

configure="cmake -S '${source_dir}' -B '${build_dir}' -G Ninja"
configure+=" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX='${prefix}'"
configure+=" -DBUILD_SHARED_LIBS=ON -DBUILD_PYTHON=OFF -DBUILD_TEST=OFF -DBUILD_CAFFE2=OFF"
configure+=" -DGLIBCXX_USE_CXX11_ABI=1 -DCMAKE_CXX_FLAGS='-D_GLIBCXX_USE_CXX11_ABI=1'"
configure+=" -DUSE_DISTRIBUTED=OFF -DUSE_MPI=OFF -DUSE_GLOO=OFF -DUSE_TENSORPIPE=OFF"
configure+=" -DUSE_FBGEMM=ON -DUSE_MKLDNN=ON -DUSE_NUMPY=OFF -DUSE_OPENMP=ON"
if [ "$use_cuda" -eq 1 ]; then
  configure="TORCH_CUDA_ARCH_LIST='${cuda_arch}' CUDA_HOME='${cuda_home}' ${configure}"
  configure+=" -DUSE_CUDA=ON -DUSE_CUDNN=ON -DUSE_NCCL=OFF -DCUDA_TOOLKIT_ROOT_DIR='${cuda_home}'"
else
  configure+=" -DUSE_CUDA=OFF -DUSE_CUDNN=OFF -DUSE_ROCM=OFF"
fi
commands+=("$configure")
commands+=("cmake --build '${build_dir}' --target install -j ${jobs}")

if [ "$dry_run" -eq 1 ]; then
  echo "# libtorch build plan (new C++ ABI, CUDA: $([ "$use_cuda" -eq 1 ] && echo "on, arch ${cuda_arch}" || echo off))"
  printf '%s\n' "${commands[@]}"
  echo "# then build ogr3mot against it:"
  echo "Torch_DIR='${prefix}/share/cmake/Torch' scripts/test.sh"
  exit 0
fi

if [ -z "$tag" ] && [ ! -f "${source_dir}/CMakeLists.txt" ]; then
  echo "build_libtorch.sh: '${source_dir}' is not a PyTorch source tree (no CMakeLists.txt)" >&2
  exit 2
fi
mkdir -p "$workdir"
for command in "${commands[@]}"; do
  echo "+ ${command}"
  bash -c "$command"
done
echo "libtorch installed in ${prefix}; use Torch_DIR='${prefix}/share/cmake/Torch'"
