#!/usr/bin/env bash
# Builds the core's libFuzzer harnesses (test/fuzz) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, runs each on a copy of its seed corpus (test/fuzz/corpus/<name>),
# and writes one JUnit file per harness (its exec count and covered edges in the case's output)
# for scripts/summarize_test_results.py. A crash, a sanitizer report, a timeout or an
# out-of-memory is a failure, its input kept beside the result file.
# Usage: scripts/fuzz.sh RESULTS_DIR [SECONDS | --runs N]
#   without SECONDS (CI): a fixed number of executions per harness from a fixed seed, so a run
#   is repeatable (about a minute each here); with SECONDS: exploration for that long each;
#   with --runs N: exploration for N executions each (the long run's target: 1e6).
# Environment: OGR3MOT_FUZZ_BUILD (default /tmp/ogr3mot_fuzz-<uid>), OGR3MOT_JOBS (2),
#              OGR3MOT_FUZZ_ONLY (harness names, default all three).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: fuzz.sh RESULTS_DIR [SECONDS]}"
seconds="${2:-}"
runs_each=""
if [ "$seconds" = "--runs" ]; then
  runs_each="${3:?usage: fuzz.sh RESULTS_DIR --runs N}"
  seconds=""
fi
build="${OGR3MOT_FUZZ_BUILD:-/tmp/ogr3mot_fuzz-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
log() { echo "[fuzz] $*"; }
# shellcheck source=scripts/cmake_build_dir.sh
source "${repo_root}/scripts/cmake_build_dir.sh"

# EIGEN_MALLOC_ALREADY_ALIGNED=1: as in scripts/sanitize.sh (Eigen and the uninstrumented PCL
# must use one allocator).
flags="-g -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all"
flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
# OGR3MOT_FUZZ_ONLY (e.g. "fuzz_tracker_step"): run only these harnesses (a long run of one).
read -r -a harnesses <<<"${OGR3MOT_FUZZ_ONLY:-fuzz_sequence_reader fuzz_config_loader fuzz_tracker_step}"
declare -A runs=([fuzz_sequence_reader]=200000 [fuzz_config_loader]=50000 [fuzz_tracker_step]=20000)
start=$(date +%s)
prepare_cmake_build_dir "$build" "$repo_root"
if ! CC=clang-14 CXX=clang++-14 cmake -S "$repo_root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
       -DCMAKE_CXX_FLAGS="$flags" -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_WITH_TORCH=OFF -DOGR3MOT_WITH_BEV=OFF \
       -DOGR3MOT_WITH_PYTHON=OFF -DOGR3MOT_FUZZ=ON -DBUILD_TESTING=OFF >"${build}.log" 2>&1 ||
   ! cmake --build "$build" -j"$jobs" --target "${harnesses[@]}" >>"${build}.log" 2>&1; then
  tail -n 30 "${build}.log"
  log "build failed (full log: ${build}.log)"
  exit 1
fi
log "build took $(($(date +%s) - start)) s"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "$results"
status=0
for harness in "${harnesses[@]}"; do
  name="${harness#fuzz_}"
  work="${build}/corpus/${name}"
  [ -n "$seconds" ] || [ -n "$runs_each" ] || rm -rf "$work"  # a repeatable run starts from the seeds alone
  mkdir -p "$work"
  if [ -n "$seconds" ]; then
    budget=(-max_total_time="$seconds")
    what="${seconds} s"
  elif [ -n "$runs_each" ]; then
    budget=(-runs="$runs_each")
    what="${runs_each} executions"
  else
    budget=(-seed=1 -runs="${runs[$harness]}")
    what="${runs[$harness]} executions, seed 1"
  fi
  log "${harness}: ${what}"
  output="${results}/fuzz-${name}.log"
  failed=0
  # New inputs go to the work folder; the seed corpus in the repository stays as it is.
  "${build}/test/fuzz/${harness}" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="${results}/fuzz-${name}-" "$work" \
    "${repo_root}/test/fuzz/corpus/${name}" >"$output" 2>&1 || failed=1
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$output" | grep -o '[0-9]*$' || echo 0)
  edges=$(grep -o 'cov: [0-9]*' "$output" | tail -n 1 | grep -o '[0-9]*' || echo 0)
  log "${harness}: ${execs} executions, ${edges} covered edges$([ "$failed" -eq 1 ] && echo ', FAILED')"
  [ "$failed" -eq 1 ] && { tail -n 30 "$output"; status=1; }
  {
    echo "<testsuites><testsuite name=\"fuzz-${name}\"><testcase name=\"${harness}\">"
    [ "$failed" -eq 1 ] && echo "<failure message=\"crash or sanitizer report (see fuzz-${name}.log)\"/>"
    echo "<system-out>${execs} executions, ${edges} covered edges (${what})</system-out>"
    echo "</testcase></testsuite></testsuites>"
  } >"${results}/fuzz-${name}.xml"
done
exit "$status"
