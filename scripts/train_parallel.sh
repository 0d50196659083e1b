#!/usr/bin/env bash
# Runs several trainings at once on one machine (e.g. the GPU device, where one small-graph
# training leaves most of the GPU idle): one line of the plan file per run,
#   <name> <train.py arguments...>
# Each run writes <out>/<name>/ (checkpoints, training_log.csv, final.pt) and <out>/<name>.log.
# Usage: scripts/train_parallel.sh PLAN OUT_DIR [MAX_PARALLEL (default 8)] [TRAIN_SECONDS (default: none)]
# With TRAIN_SECONDS, runs still going then are stopped; their last epoch's checkpoint remains.
set -uo pipefail
plan="$1"
out="$2"
parallel="${3:-8}"
seconds="${4:-0}"
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The GPU device has no venv: the tools package (ogr3mot_tools) from the tree.
export PYTHONPATH="${repo_root}/scripts${PYTHONPATH:+:${PYTHONPATH}}"
mkdir -p "$out"
limit=()
[ "$seconds" -gt 0 ] && limit=(timeout "$seconds")
while read -r name arguments; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do sleep 1; done
  # shellcheck disable=SC2086  # the plan's arguments are word-split on purpose
  "${limit[@]}" python3 "${repo_root}/scripts/train.py" $arguments --no-export \
      --out "$out/$name.pt" --checkpoints "$out/$name" >"$out/$name.log" 2>&1 &
  echo "started $name: $arguments"
done < <(grep -v '^\s*\(#\|$\)' "$plan")
wait
for log in "$out"/*.log; do echo "$(basename "$log" .log): $(grep -c 'mean loss' "$log") epochs, $(tail -n 1 "$log")"; done
