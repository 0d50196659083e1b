#!/usr/bin/env bash
# Screenshot of RViz showing the demo pipeline (launch/demo.launch rviz:=true on
# data/demo/demo.bag, played frame by frame), taken under a virtual X server (Xvfb), for the README.
# Usage: scripts/rviz_screenshot.sh [OUT.png]   (default docs/images/rviz.png; after
#        scripts/setup.sh --with-rviz). Environment: OGR3MOT_CLASSIFIER (default nmp).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-${repo_root}/docs/images/rviz.png}")"
for tool in rviz Xvfb import; do
  command -v "$tool" >/dev/null || { echo "rviz_screenshot: '$tool' missing: run scripts/setup.sh --with-rviz" >&2; exit 1; }
done
# shellcheck source=scripts/workspace_env.sh
source "${repo_root}/scripts/workspace_env.sh"
scratch="$(mktemp -d)"
pids=()
cleanup() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$scratch"; }
trap cleanup EXIT

display=":$((90 + RANDOM % 9))"
Xvfb "$display" -screen 0 1280x900x24 -nolisten tcp >"${scratch}/xvfb.log" 2>&1 &
pids+=($!)
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')"
export DISPLAY="$display" LIBGL_ALWAYS_SOFTWARE=1 ROS_MASTER_URI="http://localhost:${port}" ROS_HOME="${scratch}/ros"
# roslaunch starts the master itself (a separate roscore would race it for the port).
roslaunch -p "$port" ogr3mot demo.launch rviz:=true classifier:="${OGR3MOT_CLASSIFIER:-nmp}" device:=cpu \
  config:="${repo_root}/config/synthetic_nmp.yaml" >"${scratch}/pipeline.log" 2>&1 &
pids+=($!)
for _ in $(seq 60); do rosnode list >/dev/null 2>&1 && break; sleep 0.5; done  # the master is up
sleep 5  # RViz opens its window
python3 "${repo_root}/scripts/track_bag.py" --bag "${repo_root}/data/demo/demo.bag" >/dev/null
sleep 3  # the last markers are drawn
mkdir -p "$(dirname "$out")"
import -display "$display" -window root "$out"
echo "wrote $out"
