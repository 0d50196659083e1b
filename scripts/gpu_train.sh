#!/usr/bin/env bash
# On the GPU machine (CUDA PyTorch, a compiler, CMake; no ROS, no PCL, no internet): builds the
# training bindings (ogr3mot_py) against the machine's PyTorch and the dependency prefix of
# scripts/make_device_prefix.sh, so that training graphs are made there by the same C++ core as
# here, then runs a plan of trainings at once (scripts/train_parallel.sh; each line
# "<name> <train.py arguments>", --device cuda in them) and packs every run's final checkpoint,
# training log and console log into OUT_DIR/runs.tar.xz, to export with scripts/export_model.py
# where the deployment's torch runs.
# Usage: scripts/gpu_train.sh PREFIX.tar.xz PLAN OUT_DIR [MAX_PARALLEL (default 16)] [TRAIN_SECONDS]
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage="usage: gpu_train.sh PREFIX.tar.xz PLAN OUT_DIR [MAX_PARALLEL] [TRAIN_SECONDS]"
archive="$(realpath "${1:?${usage}}")"
plan="$(realpath "${2:?${usage}}")"
out="$(realpath -m "${3:?${usage}}")"
parallel="${4:-16}"
seconds="${5:-0}"
build=/tmp/ogr3mot_gpu_py
runs=/tmp/ogr3mot_gpu_runs
mkdir -p "${out}"
# shellcheck source=scripts/gpu_build.sh
source "${repo_root}/scripts/gpu_build.sh"
gpu_build "${archive}" "${build}" "${out}/cmake.log" ogr3mot_py
export PYTHONPATH="${build}/python${PYTHONPATH:+:${PYTHONPATH}}"
python3 -c "import ogr3mot_py, torch; print('bindings built; torch', torch.__version__, torch.cuda.get_device_name())"
"${repo_root}/scripts/train_parallel.sh" "${plan}" "${runs}" "${parallel}" "${seconds}" | tee "${out}/train.txt"
(cd "${runs}" && tar -cJf "${out}/runs.tar.xz" ./*.log ./*/final.pt ./*/training_log.csv)
