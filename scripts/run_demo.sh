#!/usr/bin/env bash
# The main job on the bundled data (data/demo: two synthetic 2 Hz scenes, 7 classes, as a bag and
# as sequence files), with the default model (models/synthetic.pt):
#   1. the full nodelet pipeline (launch/demo.launch: tracker, RViz markers, bird's-eye image in
#      one manager) on data/demo/demo.bag, frame by frame: prints frames answered, MOTA and ID
#      switches against the bag's ground truth, latency and per-stage times, and saves the
#      bird's-eye view (bev.png);
#   2. the offline CLI on the same scenes, scored by the official nuScenes devkit (AMOTA, AMOTP,
#      MOTA, IDS, FRAG, HOTA, IDF1).
# Usage: scripts/run_demo.sh [--classifier nmp|heuristic|oracle]   (after scripts/setup.sh)
# Environment: OGR3MOT_WS (build workspace), OGR3MOT_DEMO_OUT (default /tmp/ogr3mot_demo-<uid>),
#              OGR3MOT_DEVICE (cuda | cpu, default cuda: falls back to the CPU without a GPU).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv_python="${OGR3MOT_VENV:-${repo_root}/.venv}/bin/python"
out="${OGR3MOT_DEMO_OUT:-/tmp/ogr3mot_demo-$(id -u)}"
device="${OGR3MOT_DEVICE:-cuda}"
classifier="nmp"
if [ "${1:-}" = "--classifier" ]; then classifier="${2:?--classifier needs a value}"; fi
# The model's own settings (config/synthetic_nmp.yaml), or the plain synthetic config without it.
config="${repo_root}/config/synthetic_nmp.yaml"
[ "$classifier" = "nmp" ] || config="${repo_root}/config/tracker_synthetic.yaml"
model="${repo_root}/models/synthetic.pt"

# shellcheck source=scripts/workspace_env.sh
source "${repo_root}/scripts/workspace_env.sh"
mkdir -p "$out"

echo "[demo] 1/2 nodelet pipeline on data/demo/demo.bag (classifier: ${classifier})"
# A private master on a free port, so a running ROS system is not disturbed.
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://localhost:${port}" ROS_HOME="${out}/ros" ROS_LOG_DIR="${out}/ros/log"
pids=()
cleanup() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
# roslaunch starts the master itself (a separate roscore would race it for the port).
roslaunch -p "$port" ogr3mot demo.launch config:="$config" classifier:="$classifier" model:="$model" device:="$device" \
  >"${out}/pipeline.log" 2>&1 &
pids+=($!)
for _ in $(seq 60); do rosnode list >/dev/null 2>&1 && break; sleep 0.5; done  # the master is up
python3 "${repo_root}/scripts/track_bag.py" --bag "${repo_root}/data/demo/demo.bag" --bev-image "${out}/bev.png" \
  --json "${out}/pipeline_metrics.json"
cleanup
pids=()

echo "[demo] 2/2 offline CLI on the same scenes, scored with the official nuScenes devkit"
sequences=("${repo_root}"/data/demo/sequences/*.json)
"${workspace}/devel/lib/ogr3mot/ogr3mot_track" --config "$config" --classifier "$classifier" --model "$model" \
  --device "$device" --output "${out}/results.json" --quiet "${sequences[@]}" 2>"${out}/ogr3mot_track.log"
"$venv_python" "${repo_root}/scripts/sequences_to_nuscenes.py" "${sequences[@]}" \
  --dataroot "${out}/ground_truth" --version v1.0-demo --split demo >/dev/null
"$venv_python" "${repo_root}/scripts/evaluate.py" --results "${out}/results.json" \
  --dataroot "${out}/ground_truth" --version v1.0-demo --split demo --out "${out}/evaluation" \
  --title "ogr3mot (${classifier}) on the demo scenes" 2>/dev/null
"${workspace}/devel/lib/ogr3mot/ogr3mot_bev" --sequence "${sequences[0]}" --results "${out}/results.json" \
  --output "${out}/bev_offline.mp4" >/dev/null
echo "[demo] outputs in ${out}: bev.png (pipeline), bev_offline.mp4, evaluation/ (metrics.json, metrics.md, per_class.png)"
