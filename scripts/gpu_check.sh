#!/usr/bin/env bash
# On the GPU machine (CUDA PyTorch, nvcc, CMake; no ROS, no PCL): builds the torch classifier and
# its checks through the top-level CMakeLists.txt (plain CMake, test/device), then for each
# shipped model writes a parity case from a graph shard (Python scores on CUDA and CPU), runs the
# C++ NmpClassifier on it (scores and time per graph: eager on the CPU and CUDA, CUDA graphs with
# their GPU memory) and times the Python model on CUDA, eager and with CUDA graphs.
# Usage: scripts/gpu_check.sh SHARD_DIR OUT_DIR [OPENSSL_PREFIX]
#   SHARD_DIR holds kitti/epoch-0.npz and synthetic/epoch-0.npz, optionally dense/epoch-0.npz
#   (nuScenes scale), from scripts/export_graphs.py or the bindings' generate_graphs +
#   graph_shards.save_shard; OPENSSL_PREFIX: include/ and lib/ of OpenSSL's libcrypto where the
#   machine has no development package. Exits non-zero if any case failed (the others still run).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The GPU device has no venv: the tools package (ogr3mot_tools) from the tree.
export PYTHONPATH="${repo_root}/scripts${PYTHONPATH:+:${PYTHONPATH}}"
shards="${1:?usage: gpu_check.sh SHARD_DIR OUT_DIR [OPENSSL_PREFIX]}"
out="${2:?usage: gpu_check.sh SHARD_DIR OUT_DIR [OPENSSL_PREFIX]}"
build=/tmp/ogr3mot_gpu_check
cmake_args=(-DCMAKE_BUILD_TYPE=Release -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_DEVICE_CHECKS=ON -DBUILD_TESTING=OFF
  "-DCMAKE_PREFIX_PATH=$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)')")
if [ -n "${3:-}" ]; then
  cmake_args+=("-DOPENSSL_ROOT_DIR=$3")
  export LD_LIBRARY_PATH="$3/lib:${LD_LIBRARY_PATH:-}"
fi
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "${out}/gpu.txt"
cmake -S "$repo_root" -B "$build" "${cmake_args[@]}" >"${out}/cmake.log" 2>&1 || { tail -n 40 "${out}/cmake.log"; exit 1; }
grep "ogr3mot components" "${out}/cmake.log"
cmake --build "$build" -j"$(nproc)" --target torch_model_check nmp_parity_check >>"${out}/cmake.log" 2>&1 ||
  { tail -n 40 "${out}/cmake.log"; exit 1; }
# model:shard cases; the dense (nuScenes-scale) shard where SHARD_DIR has one.
cases=(kitti:kitti synthetic:synthetic)
[ -f "${shards}/dense/epoch-0.npz" ] && cases+=(synthetic:dense)
for case in "${cases[@]}"; do
  model=${case%%:*} shard="${shards}/${case##*:}/epoch-0.npz"
  info="${repo_root}/models/${model}.json"
  window=$(python3 -c "import json; print(json.load(open('$info'))['window_frames'])")
  velocity=$(python3 -c "import json; print(int(json.load(open('$info'))['use_velocity']))")
  python3 "${repo_root}/test/device/make_parity_case.py" --model "${repo_root}/models/${model}.pt" \
    --shard "$shard" --graphs 200 --out "/tmp/${model}.case"
  echo "== ${model}.pt on ${shard}"
  # Eager CPU, eager CUDA and CUDA graphs; a failed case is reported and the others still run.
  "${build}/test/device/nmp_parity_check" "${repo_root}/models/${model}.pt" "/tmp/${model}.case" \
    "$window" "$velocity" || echo "FAILED: ${case}"
  python3 "${repo_root}/scripts/benchmark_nmp.py" --model "${repo_root}/models/${model}.pt" \
    --shard "$shard" --device cuda --graphs 200
  python3 "${repo_root}/scripts/benchmark_cuda_graphs.py" --model "${repo_root}/models/${model}.pt" \
    --shard "$shard" || echo "FAILED: Python CUDA graphs, ${case}"
done 2>&1 | tee "${out}/parity.txt"
# TorchModel on CUDA against the CPU with the unit tests' segment-sum model (index_add_ on CUDA).
python3 "${repo_root}/test/fixtures/make_segment_sum_model.py" --model /tmp/segment_sum.pt \
  --expected /tmp/segment_sum_expected.json
"${build}/test/device/torch_model_check" /tmp/segment_sum.pt 2>&1 | tee -a "${out}/parity.txt"
! grep -q "^FAILED" "${out}/parity.txt"
