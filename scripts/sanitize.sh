#!/usr/bin/env bash
# Builds the ROS-free core's GoogleTests, the torch classifier and the offline CLI with plain
# CMake (no catkin, no ROS: the build a GPU machine or a ROS 2 port uses; docs/architecture.md)
# and AddressSanitizer + UndefinedBehaviorSanitizer (any report stops the program:
# -fno-sanitize-recover=all, halt_on_error=1), runs every core gtest and a set of CLI cases on
# good and bad input under them, and writes JUnit files for scripts/summarize_test_results.py.
# Usage: scripts/sanitize.sh RESULTS_DIR
# Environment: OGR3MOT_WS_SANITIZE (build folder, default /tmp/ogr3mot_ws_sanitize-<uid>),
#              OGR3MOT_JOBS (2), OGR3MOT_VENV, Torch_DIR (another libtorch).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: sanitize.sh RESULTS_DIR}"
workspace="${OGR3MOT_WS_SANITIZE:-/tmp/ogr3mot_ws_sanitize-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
venv_dir="${OGR3MOT_VENV:-${repo_root}/.venv}"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
log() { echo "[sanitize] $*"; }
# shellcheck source=scripts/cmake_build_dir.sh
source "${repo_root}/scripts/cmake_build_dir.sh"

# EIGEN_MALLOC_ALREADY_ALIGNED=1: under ASan Eigen would switch its aligned allocator to a
# hand-made one (it tests __SANITIZE_ADDRESS__), while the uninstrumented PCL keeps glibc's; a
# point cloud allocated by one and freed by the other is then a false heap-buffer-overflow.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
# The core's tests only: no libtorch model runs here (libtorch itself is not instrumented).
mapfile -t tests < <(cd "${repo_root}/test/unit" && ls test_*.cpp | sed 's/\.cpp$//' | grep -v '^test_torch_model$')

start=$(date +%s)
log "building ${#tests[@]} core gtests, the torch classifier and ogr3mot_track with plain CMake, ASan + UBSan, in ${workspace} (-j${jobs})"
# BEV stays on for its gtest; the bindings are not needed here.
cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$flags"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
  -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_WITH_PYTHON=OFF)
[ -n "${Torch_DIR:-}" ] && cmake_args+=("-DTorch_DIR=${Torch_DIR}")
prepare_cmake_build_dir "$workspace" "$repo_root"
if ! cmake -S "$repo_root" -B "$workspace" "${cmake_args[@]}" >"${workspace}/build.log" 2>&1 ||
   ! cmake --build "$workspace" -j"$jobs" --target "${tests[@]}" ogr3mot_torch ogr3mot_track \
       >>"${workspace}/build.log" 2>&1; then
  tail -n 30 "${workspace}/build.log"
  log "build failed (full log: ${workspace}/build.log)"
  exit 1
fi
grep "ogr3mot components" "${workspace}/build.log" | sed 's/^-- /[sanitize] /'
if grep -q '^catkin_DIR' "${workspace}/CMakeCache.txt"; then
  log "the plain build looked for catkin"
  exit 1
fi
log "build took $(($(date +%s) - start)) s"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=${repo_root}/test/sanitizers/lsan.supp:print_suppressions=0"
mkdir -p "$results"
for test in "${tests[@]}"; do
  if "${workspace}/test/${test}" --gtest_output="xml:${results}/sanitize-${test}.xml" \
      >"${results}/sanitize-${test}.log" 2>&1; then
    log "${test}: clean"
  else
    log "${test}: FAILED (log: ${results}/sanitize-${test}.log)"
    tail -n 20 "${results}/sanitize-${test}.log"
    # A sanitizer report ends the program before GoogleTest writes its file: write a failure.
    [ -s "${results}/sanitize-${test}.xml" ] ||
      printf '<testsuites><testsuite name="%s"><testcase name="sanitizer"><failure/></testcase></testsuite></testsuites>\n' \
        "$test" >"${results}/sanitize-${test}.xml"
  fi
done

log "CLI cases under the sanitizers"
"${venv_dir}/bin/python" "${repo_root}/test/sanitizers/cli_cases.py" \
  --binary "${workspace}/ogr3mot_track" --junit "${results}/sanitize-cli.xml"
