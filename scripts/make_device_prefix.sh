#!/usr/bin/env bash
# Packs what the core library needs beyond a CUDA libtorch, from this Debian machine's packages,
# into one archive for a GPU machine that has CUDA PyTorch, a compiler and CMake but no ROS, no
# PCL and no internet: headers, CMake package files and shared libraries of PCL (common, kdtree,
# octree, search), FLANN, Eigen, yaml-cpp, nlohmann_json, LZ4, OpenSSL's libcrypto and the Boost
# parts PCL's headers and CMake files reach. Paths keep their Debian layout under usr/, so the
# packages' own relative CMake files work there: configure with CMAKE_PREFIX_PATH=<prefix>/usr and
# run with LD_LIBRARY_PATH=<prefix>/usr/lib/x86_64-linux-gnu (scripts/gpu_runtime.sh does both).
# Needs the packages scripts/setup.sh installs. Usage: scripts/make_device_prefix.sh OUT.tar.xz
set -euo pipefail

out="$(realpath -m "${1:?usage: make_device_prefix.sh OUT.tar.xz}")"
mkdir -p "$(dirname "${out}")"
arch=x86_64-linux-gnu
lib=/usr/lib/${arch}
boost=1.74.0

paths=(
  /usr/include/pcl-1.13 /usr/include/eigen3 /usr/include/flann /usr/include/yaml-cpp /usr/include/nlohmann
  /usr/include/lz4.h /usr/include/lz4hc.h /usr/include/lz4frame.h
  /usr/include/openssl /usr/include/${arch}/openssl
  ${lib}/cmake/pcl ${lib}/cmake/yaml-cpp /usr/share/eigen3/cmake /usr/share/cmake/nlohmann_json
  ${lib}/cmake/Boost-${boost} ${lib}/cmake/BoostDetectToolset-${boost}.cmake ${lib}/cmake/boost_headers-${boost}
)
# No flann.pc: it requires hdf5's, and PCL's FindFLANN would then link a libhdf5 the core never
# uses (and the GPU machine may lack); without it FindFLANN finds the headers and flann_cpp.
# Boost: the header trees PCL's headers include (mpl, preprocessor, ...), and the compiled parts
# PCLConfig.cmake asks for by name although the core links none of them.
for part in config core detail mpl predef preprocessor type_traits; do paths+=(/usr/include/boost/${part}); done
for file in config.hpp current_function.hpp ref.hpp version.hpp cstdint.hpp; do paths+=(/usr/include/boost/${file}); done
for component in system filesystem date_time iostreams serialization atomic; do
  paths+=(${lib}/cmake/boost_${component}-${boost})
  paths+=(${lib}/libboost_${component}.so ${lib}/libboost_${component}.so.${boost})
done
for name in pcl_common pcl_kdtree pcl_octree pcl_search; do paths+=(${lib}/lib${name}.so*); done
for name in flann_cpp yaml-cpp lz4 crypto; do paths+=(${lib}/lib${name}.so*); done

for path in "${paths[@]}"; do
  [ -e "${path}" ] || { echo "make_device_prefix: missing ${path} (run scripts/setup.sh)" >&2; exit 1; }
done
tar -C / -cJf "${out}" "${paths[@]#/}"
echo "wrote ${out} ($(du -h "${out}" | cut -f1))"
