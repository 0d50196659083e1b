#!/usr/bin/env bash
# Builds the core, the torch classifier, the CLI and the core's GoogleTests with plain CMake (no
# catkin, no ROS: the build a GPU machine or a ROS 2 port uses; docs/architecture.md) and runs
# the tests with ctest, writing a JUnit file for scripts/summarize_test_results.py.
# Usage: scripts/build_plain.sh RESULTS_DIR
# Environment: OGR3MOT_PLAIN_BUILD (default /tmp/ogr3mot_plain-<uid>), OGR3MOT_JOBS (2),
#              Torch_DIR (another libtorch).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: build_plain.sh RESULTS_DIR}"
build="${OGR3MOT_PLAIN_BUILD:-/tmp/ogr3mot_plain-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
log() { echo "[plain] $*"; }

# Optional components this step does not need are switched off (the switches are under test too).
cmake_args=(-DCMAKE_BUILD_TYPE=Release -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_WITH_PYTHON=OFF -DOGR3MOT_WITH_BEV=OFF)
[ -n "${Torch_DIR:-}" ] && cmake_args+=("-DTorch_DIR=${Torch_DIR}")
start=$(date +%s)
if ! cmake -S "$repo_root" -B "$build" "${cmake_args[@]}" >"${build}.log" 2>&1 ||
   ! cmake --build "$build" -j"$jobs" >>"${build}.log" 2>&1; then
  tail -n 30 "${build}.log"
  log "build failed (full log: ${build}.log)"
  exit 1
fi
grep "ogr3mot components" "${build}.log" | sed 's/^-- /[plain] /'
if grep -q '^catkin_DIR' "${build}/CMakeCache.txt"; then
  log "the plain build looked for catkin"
  exit 1
fi
log "build took $(($(date +%s) - start)) s"
mkdir -p "$results"
ctest --test-dir "$build" --output-on-failure --output-junit "${results}/plain-ctest.xml" || log "ctest failed"
