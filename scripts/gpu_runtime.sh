#!/usr/bin/env bash
# On the GPU machine (CUDA PyTorch, a compiler, CMake; no ROS, no PCL, no internet): builds the
# offline tracker ogr3mot_track against the machine's CUDA libtorch and the dependency prefix of
# scripts/make_device_prefix.sh, then measures the complete per-frame step
# (scripts/benchmark_runtime.py: graph generation, NMP + classification, post-processing; mean,
# p50, p99) with the shipped models, the classifier on the CPU (one thread), eager CUDA, CUDA
# graphs, and CUDA graphs with TF32 (cuda_precision: tf32), on KITTI val and on the generated
# nuScenes-scale set. Keeps every run's tracking results
# and says whether the CUDA runs tracked exactly what the CPU run tracked; packs the results into
# OUT_DIR/results.tar.xz.
# Usage: scripts/gpu_runtime.sh PREFIX.tar.xz KITTI_VAL_SEQUENCE_DIR OUT_DIR [REPEAT]
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
archive="$(realpath "${1:?usage: gpu_runtime.sh PREFIX.tar.xz KITTI_VAL_SEQUENCE_DIR OUT_DIR [REPEAT]}")"
kitti="$(realpath "${2:?usage: gpu_runtime.sh PREFIX.tar.xz KITTI_VAL_SEQUENCE_DIR OUT_DIR [REPEAT]}")"
out="$(realpath -m "${3:?usage: gpu_runtime.sh PREFIX.tar.xz KITTI_VAL_SEQUENCE_DIR OUT_DIR [REPEAT]}")"
repeat="${4:-3}"
export PYTHONPATH="${repo_root}/scripts${PYTHONPATH:+:${PYTHONPATH}}"
prefix=/tmp/ogr3mot_prefix
build=/tmp/ogr3mot_gpu_track
arch=x86_64-linux-gnu
mkdir -p "${out}" "${prefix}"

tar -C "${prefix}" -xJf "${archive}"
# Debian keeps OpenSSL's configuration headers in the multiarch folder, a default include path
# there but not here.
cp "${prefix}/usr/include/${arch}/openssl/"* "${prefix}/usr/include/openssl/"
export LD_LIBRARY_PATH="${prefix}/usr/lib/${arch}${LD_LIBRARY_PATH:+:${LD_LIBRARY_PATH}}"
torch_prefix="$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)')"
python3 -c "import torch; print('torch', torch.__version__, 'cuda', torch.version.cuda, torch.cuda.get_device_name())" |
  tee "${out}/device.txt"
cmake -S "${repo_root}" -B "${build}" -DCMAKE_BUILD_TYPE=Release -DOGR3MOT_WITH_ROS=OFF -DBUILD_TESTING=OFF \
  "-DCMAKE_PREFIX_PATH=${prefix}/usr;${torch_prefix}" "-DOPENSSL_ROOT_DIR=${prefix}/usr" \
  "-DFLANN_ROOT=${prefix}/usr/lib/${arch}" "-DOGR3MOT_LZ4_LIBRARY=${prefix}/usr/lib/${arch}/liblz4.so" >"${out}/cmake.log" 2>&1 ||
  { tail -n 40 "${out}/cmake.log"; exit 1; }
grep "ogr3mot components" "${out}/cmake.log"
cmake --build "${build}" -j"$(nproc)" --target ogr3mot_track >>"${out}/cmake.log" 2>&1 ||
  { tail -n 40 "${out}/cmake.log"; exit 1; }
binary="$(find "${build}" -name ogr3mot_track -type f -perm -u+x | head -n 1)"

# set:config:model, each run in every mode below; OGR3MOT_GPU_CASES replaces the list (e.g.
# "kitti:kitti_ensemble_nmp:kitti_ensemble", config/<config>.yaml with models/<model>.pt).
read -r -a cases <<<"${OGR3MOT_GPU_CASES:-kitti:kitti_nmp:kitti dense:synthetic_nmp:synthetic}"
for case in "${cases[@]}"; do
  IFS=: read -r set config model <<<"${case}"
  # mode:cuda_graphs:cuda_precision
  for mode_config in cpu:false:fp32 cuda:false:fp32 cuda_graphs:true:fp32 cuda_graphs_tf32:true:tf32; do
    IFS=: read -r mode graphs precision <<<"${mode_config}"
    printf 'extends: %s\ncuda_graphs: %s\ncuda_precision: %s\n' "${repo_root}/config/${config}.yaml" \
      "${graphs}" "${precision}" >"${out}/${config}_${mode}.yaml"
  done
  if [ "${set}" = kitti ]; then input=(--sequences "${kitti}"/*.json); else input=(--generate); fi
  for mode in cpu cuda cuda_graphs cuda_graphs_tf32; do
    device=cuda
    [ "${mode}" = cpu ] && device=cpu
    config_file="${out}/${config}_${mode}.yaml"
    echo "== ${set}, ${model}.pt, ${mode}"
    python3 "${repo_root}/scripts/benchmark_runtime.py" "${input[@]}" --config "${config_file}" --classifier nmp \
      --model "${repo_root}/models/${model}.pt" --device "${device}" --binary "${binary}" --repeat "${repeat}" \
      --json "${out}/${set}_${model}_${mode}.json" --results "${out}/${set}_${model}_${mode}_results.json"
  done
  for mode in cuda cuda_graphs cuda_graphs_tf32; do
    if cmp -s "${out}/${set}_${model}_cpu_results.json" "${out}/${set}_${model}_${mode}_results.json"; then
      echo "${set}, ${model}.pt: ${mode} tracked exactly what the CPU tracked (results files identical)"
    else
      echo "${set}, ${model}.pt: ${mode} results differ from the CPU's"
    fi
  done
done 2>&1 | tee "${out}/runtime.txt"
# One archive of every run's tracking results, to score them where the devkit is.
(cd "${out}" && tar -cJf results.tar.xz ./*_results.json)
