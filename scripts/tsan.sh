#!/usr/bin/env bash
# Builds the tracker nodelet and test/ros/test_tracker_threads.cpp with ThreadSanitizer in a
# catkin workspace of its own (no libtorch, no bindings: the test runs the heuristic classifier)
# and runs that rostest under it: callbacks, ~reset, reconfigure and unload from several threads.
# Any race report stops the test process (halt_on_error=1), which fails the rostest. Writes the
# JUnit files for scripts/summarize_test_results.py as tsan-*.xml (rostest's wrapper file as
# rostest-tsan-*.xml), and a failing tsan-reports.xml when any report was written.
# Usage: scripts/tsan.sh RESULTS_DIR
# Environment: OGR3MOT_WS_TSAN (workspace, default /tmp/ogr3mot_ws_tsan-<uid>), OGR3MOT_JOBS (2),
#              OGR3MOT_TSAN_HALT (1; 0 lets a run go on and collect every report, to diagnose).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: tsan.sh RESULTS_DIR}"
workspace="${OGR3MOT_WS_TSAN:-/tmp/ogr3mot_ws_tsan-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
log() { echo "[tsan] $*"; }

start=$(date +%s)
"${repo_root}/scripts/make_workspace.sh" "$workspace" >/dev/null
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=thread"
cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$flags"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread"
  -DOGR3MOT_WITH_TORCH=OFF -DOGR3MOT_WITH_PYTHON=OFF -DCATKIN_ENABLE_TESTING=ON)
log "building the tracker nodelet and test_tracker_threads_ros with ThreadSanitizer in ${workspace} (-j${jobs})"
cd "$workspace"
if ! catkin_make -j"$jobs" "${cmake_args[@]}" ogr3mot_nodelets test_tracker_threads_ros \
    >"${workspace}/build.log" 2>&1; then
  tail -n 30 "${workspace}/build.log"
  log "build failed (full log: ${workspace}/build.log)"
  exit 1
fi
log "build took $(($(date +%s) - start)) s"

set +u
# shellcheck disable=SC1091
source "${workspace}/devel/setup.bash"
set -u
# Suppressions: only frames outside ogr3mot (test/sanitizers/tsan.supp says why for each).
reports="${workspace}/tsan-report"
rm -rf "${workspace}/build/test_results" "${reports}".*
export TSAN_OPTIONS="halt_on_error=${OGR3MOT_TSAN_HALT:-1}:second_deadlock_stack=1:ignore_noninstrumented_modules=1:log_path=${reports}:suppressions=${repo_root}/test/sanitizers/tsan.supp"
catkin_make -j1 run_tests_ogr3mot_rostest_test_ros_tracker_threads.test >"${workspace}/run.log" 2>&1 || true
unset TSAN_OPTIONS
mkdir -p "$results"
found=0
for file in "${workspace}"/build/test_results/ogr3mot/*tracker_threads*.xml; do
  [ -f "$file" ] || continue
  name="$(basename "$file")"
  # rostest's wrapper file keeps its prefix (it counts only when it failed).
  case "$name" in
    rostest-*) cp "$file" "${results}/rostest-tsan-${name#rostest-}" ;;
    *) cp "$file" "${results}/tsan-${name}" ;;
  esac
  found=1
done
[ "$found" -eq 1 ] || log "no result file (see ${workspace}/run.log)"
# A report after the test cases passed (e.g. at shutdown) fails the step too.
if compgen -G "${reports}.*" >/dev/null; then
  cat "${reports}".* | head -n 60
  log "ThreadSanitizer reported: ${reports}.*"
  cat >"${results}/tsan-reports.xml" <<XML
<testsuite name="tsan" tests="1"><testcase name="no_race_reports"><failure message="ThreadSanitizer reported"/></testcase></testsuite>
XML
fi
log "took $(($(date +%s) - start)) s in all"
