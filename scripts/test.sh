#!/usr/bin/env bash
# Builds ogr3mot in a catkin workspace outside the source tree and runs ALL tests: GoogleTest unit
# tests, rostests (through catkin's run_tests), pytest, lint, the sanitizer step (a plain-CMake
# build without ROS), the ThreadSanitizer step (the tracker nodelet) and a fuzzing smoke run.
# Ends with one summary line:
#   ogr3mot tests: N passed, M failed
# and exits non-zero if anything failed or did not run.
# Usage: scripts/test.sh            (set-up is scripts/setup.sh; README runs both)
# Environment: OGR3MOT_WS (workspace, default /tmp/ogr3mot_ws-<uid>), OGR3MOT_VENV,
#              OGR3MOT_JOBS (parallel build jobs, default 2), Torch_DIR (another libtorch).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
workspace="${OGR3MOT_WS:-/tmp/ogr3mot_ws-$(id -u)}"
venv_dir="${OGR3MOT_VENV:-${repo_root}/.venv}"
jobs="${OGR3MOT_JOBS:-2}"

# catkin and the ROS tools need Debian's interpreter first on PATH (not a pyenv shim).
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

log() { echo "[test] $*"; }

results_dir="${workspace}/build/test_results"
if ! OGR3MOT_WS="$workspace" OGR3MOT_JOBS="$jobs" "${repo_root}/scripts/build_workspace.sh" --with-tests >/dev/null; then
  echo "ogr3mot tests: 0 passed, 1 failed (build failed)"
  exit 1
fi
rm -rf "$results_dir"
cd "$workspace"

set +u
# shellcheck disable=SC1091
source "${workspace}/devel/setup.bash"
set -u

log "running GoogleTest and rostest (catkin run_tests)"
# run_tests exits 0 even when tests fail: the result files decide (summarize below).
catkin_make -j1 run_tests 2>&1 | grep -E "^\[ *(RUN|OK|FAILED|PASSED) *\]|^\[ROSTEST\]|FAILURE|Error" || true

log "running pytest"
mkdir -p "${results_dir}/ogr3mot"
pytest_status=0
OGR3MOT_DEVEL="${workspace}/devel" "${venv_dir}/bin/python" -m pytest -q -p no:cacheprovider "${repo_root}/test/python" \
  --junitxml="${results_dir}/ogr3mot/pytest.xml" || pytest_status=$?
[ "$pytest_status" -le 1 ] || log "pytest exited with status ${pytest_status}"

log "format and lint checks (scripts/lint.sh)"
"${repo_root}/scripts/lint.sh" "${results_dir}/ogr3mot" || log "lint step failed"

log "plain CMake without ROS: the core gtests and CLI cases under ASan + UBSan (scripts/sanitize.sh)"
sanitize_start=$(date +%s)
"${repo_root}/scripts/sanitize.sh" "${results_dir}/ogr3mot" || log "sanitizer step failed"
log "sanitizer step took $(($(date +%s) - sanitize_start)) s"

log "the tracker nodelet driven from several threads under ThreadSanitizer (scripts/tsan.sh)"
tsan_start=$(date +%s)
"${repo_root}/scripts/tsan.sh" "${results_dir}/ogr3mot" || log "ThreadSanitizer step failed"
log "ThreadSanitizer step took $(($(date +%s) - tsan_start)) s"

log "fuzzing the sequence reader, config loader and tracker step, a fixed seed and count each (scripts/fuzz.sh)"
fuzz_start=$(date +%s)
"${repo_root}/scripts/fuzz.sh" "${results_dir}/ogr3mot" || log "fuzz step failed"
log "fuzz step took $(($(date +%s) - fuzz_start)) s"

# Every GoogleTest source must have produced a result file (a crashed or unbuilt test counts).
expected=(--expect pytest --expect rostest-test_ros_detection_filter --expect rosunit-detection_filter_ros
  --expect rostest-test_ros_launch_config --expect rosunit-launch_config
  --expect rostest-test_ros_soak --expect rosunit-soak
  --expect rostest-test_ros_node_exit --expect rosunit-node_exit
  --expect rostest-test_ros_sim_time --expect rosunit-sim_time
  --expect rostest-test_ros_tracker_threads --expect rosunit-tracker_threads --expect tsan-rosunit-tracker_threads)
for variant in nmp heuristic; do
  expected+=(--expect "rostest-test_ros_bag_regression_${variant}" --expect "rosunit-bag_regression_${variant}")
done
for source in "${repo_root}"/test/unit/test_*.cpp; do
  expected+=(--expect "gtest-$(basename "$source" .cpp)")
  [ "$(basename "$source" .cpp)" = test_torch_model ] || expected+=(--expect "sanitize-$(basename "$source" .cpp)")
done
expected+=(--expect sanitize-cli --expect lint)
for harness in sequence_reader config_loader tracker_step; do expected+=(--expect "fuzz-${harness}"); done
"${venv_dir}/bin/python" "${repo_root}/scripts/summarize_test_results.py" "$results_dir" "${expected[@]}"
