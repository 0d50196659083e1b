#!/usr/bin/env bash
# The main job on the bundled data (data/demo: two synthetic 2 Hz scenes, 7 classes): builds
# ogr3mot, tracks the scenes online with the offline CLI (per-stage latency at the end), writes
# their ground truth in the nuScenes schema and scores the tracks with the official devkit
# (AMOTA, AMOTP, MOTA, IDS, FRAG, HOTA, IDF1).
# Usage: scripts/run_demo.sh [--classifier heuristic|oracle]   (after scripts/setup.sh)
# Environment: OGR3MOT_WS (build workspace), OGR3MOT_DEMO_OUT (default /tmp/ogr3mot_demo-<uid>).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv_python="${OGR3MOT_VENV:-${repo_root}/.venv}/bin/python"
out="${OGR3MOT_DEMO_OUT:-/tmp/ogr3mot_demo-$(id -u)}"
classifier="heuristic"
if [ "${1:-}" = "--classifier" ]; then classifier="${2:?--classifier needs a value}"; fi

workspace="$("${repo_root}/scripts/build_workspace.sh" | tail -n 1)"
mkdir -p "$out"
sequences=("${repo_root}"/data/demo/sequences/*.json)

echo "[demo] tracking ${#sequences[@]} scenes (classifier: ${classifier})"
"${workspace}/devel/lib/ogr3mot/ogr3mot_track" --config "${repo_root}/config/tracker.yaml" \
  --classifier "$classifier" --output "${out}/results.json" --quiet "${sequences[@]}"

echo "[demo] scoring with the official nuScenes devkit"
"$venv_python" "${repo_root}/scripts/sequences_to_nuscenes.py" "${sequences[@]}" \
  --dataroot "${out}/ground_truth" --version v1.0-demo --split demo >/dev/null
"$venv_python" "${repo_root}/scripts/evaluate.py" --results "${out}/results.json" \
  --dataroot "${out}/ground_truth" --version v1.0-demo --split demo --out "${out}/evaluation" \
  --title "ogr3mot (${classifier}) on the demo scenes" 2>/dev/null
echo "[demo] reports in ${out}/evaluation (metrics.json, metrics.md, per_class.png)"
