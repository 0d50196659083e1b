#!/usr/bin/env bash
# Builds ogr3mot (and its tests) in a catkin workspace outside the source tree.
# Usage: scripts/build_workspace.sh [--with-tests]
# Environment: OGR3MOT_WS (default /tmp/ogr3mot_ws-<uid>), OGR3MOT_JOBS (default 2),
#              Torch_DIR (another libtorch). Prints the workspace path on its last line.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
workspace="${OGR3MOT_WS:-/tmp/ogr3mot_ws-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
with_tests=0
[ "${1:-}" = "--with-tests" ] && with_tests=1

# catkin and the ROS tools need Debian's interpreter first on PATH (not a pyenv shim).
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
log() { echo "[build] $*" >&2; }

"${repo_root}/scripts/make_workspace.sh" "$workspace" >&2
if [ "$with_tests" -eq 1 ]; then
  # Test-only message packages (test/msgs: stand-ins for vision_msgs, ...) so that the optional
  # adapters are built and tested where Debian has no package for their messages.
  for package in "${repo_root}"/test/msgs/*/; do
    link="${workspace}/src/$(basename "$package")"
    [ "$(readlink -f "$link" 2>/dev/null)" = "$(readlink -f "$package")" ] || { rm -rf "$link"; ln -s "$package" "$link"; }
  done
fi
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
[ -n "${Torch_DIR:-}" ] && cmake_args+=("-DTorch_DIR=${Torch_DIR}")

build_failed() {
  log "build failed: $1 (full log: ${workspace}/build.log)"
  tail -n 40 "${workspace}/build.log" >&2
  exit 1
}

cd "$workspace"
log "building in ${workspace} (-j${jobs})"
catkin_make -j"$jobs" "${cmake_args[@]}" >"${workspace}/build.log" 2>&1 || build_failed "catkin_make"
if [ "$with_tests" -eq 1 ]; then
  # Python rostests need a second configure in a fresh workspace (the cached env has an empty
  # PYTHONPATH on the first run).
  catkin_make --force-cmake -j"$jobs" "${cmake_args[@]}" >>"${workspace}/build.log" 2>&1 ||
    build_failed "catkin_make --force-cmake"
  log "building tests"
  catkin_make -j"$jobs" tests >>"${workspace}/build.log" 2>&1 || build_failed "catkin_make tests"
fi
echo "$workspace"
