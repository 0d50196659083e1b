# Sourced by the scripts that run on the GPU machine (CUDA PyTorch, a compiler, CMake; no ROS, no
# PCL, no internet): gpu_build PREFIX.tar.xz BUILD_DIR LOG TARGET... unpacks the dependency prefix
# of scripts/make_device_prefix.sh, configures the plain-CMake build (no ROS) against the
# machine's CUDA libtorch and builds the targets; LD_LIBRARY_PATH then finds the prefix's
# libraries. Its build log goes to LOG; on failure it prints the log's tail and returns 1.
# shellcheck shell=bash
gpu_build() {
  local archive="$1" build="$2" log="$3"
  shift 3
  local prefix=/tmp/ogr3mot_prefix arch=x86_64-linux-gnu torch_prefix pybind11_dir
  mkdir -p "${prefix}"
  tar -C "${prefix}" -xJf "${archive}"
  # Debian keeps OpenSSL's configuration headers in the multiarch folder, a default include path
  # there but not here.
  cp "${prefix}/usr/include/${arch}/openssl/"* "${prefix}/usr/include/openssl/"
  export LD_LIBRARY_PATH="${prefix}/usr/lib/${arch}${LD_LIBRARY_PATH:+:${LD_LIBRARY_PATH}}"
  torch_prefix="$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)')"
  # The machine's pybind11 (for the bindings), if its Python has one.
  pybind11_dir="$(python3 -m pybind11 --cmakedir 2>/dev/null || true)"
  cmake -S "${repo_root}" -B "${build}" -DCMAKE_BUILD_TYPE=Release -DOGR3MOT_WITH_ROS=OFF -DBUILD_TESTING=OFF \
    "-DCMAKE_PREFIX_PATH=${prefix}/usr;${torch_prefix}" "-DOPENSSL_ROOT_DIR=${prefix}/usr" \
    "-DFLANN_ROOT=${prefix}/usr/lib/${arch}" "-DOGR3MOT_LZ4_LIBRARY=${prefix}/usr/lib/${arch}/liblz4.so" \
    ${pybind11_dir:+"-Dpybind11_DIR=${pybind11_dir}"} >"${log}" 2>&1 ||
    { tail -n 40 "${log}"; return 1; }
  grep "ogr3mot components" "${log}"
  cmake --build "${build}" -j"$(nproc)" --target "$@" >>"${log}" 2>&1 || { tail -n 40 "${log}"; return 1; }
}
