#!/usr/bin/env python3
"""The per-frame budget under a dense burst (docs/reliability.md): a few frames with thousands of
detections packed into a small area (a clutter storm, a broken detector), tracked by the CLI on
one core; prints peak memory, time per frame and what the budget cut.

Example:
  scripts/benchmark_dense.py --detections 20000 --frames 3                         # heuristic
  scripts/benchmark_dense.py --detections 20000 --frames 3 --model models/synthetic.pt \\
      --config config/synthetic_nmp.yaml"""
from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from ogr3mot_tools.synthetic import CLASS_PROFILES
from ogr3mot_tools.workspace import workspace_binary

REPO = Path(__file__).resolve().parents[1]


def dense_sequence(detections: int, frames: int, area_m: float, seed: int) -> dict:
    """`detections` in all, spread evenly over the frames, uniform over a square of area_m."""
    rng = np.random.default_rng(seed)
    names = list(CLASS_PROFILES)
    records = []
    for k in range(frames):
        boxes = []
        for _ in range(detections // frames):
            name = str(rng.choice(names))
            x, y = rng.uniform(-area_m / 2, area_m / 2, 2)
            boxes.append({"translation": [float(x), float(y), 1.0], "size": list(CLASS_PROFILES[name]["size"]),
                          "yaw": float(rng.uniform(-3, 3)), "class": name, "score": float(rng.uniform(0.05, 1.0)),
                          "velocity": [float(v) for v in rng.normal(0, 2, 2)], "gt_instance": None})
        records.append({"sample_token": f"dense-{k:06d}", "timestamp": 0.5 * k,
                        "ego_pose": {"translation": [0.0, 0.0, 0.0], "rotation": [1.0, 0.0, 0.0, 0.0]},
                        "detections": boxes, "ground_truth": []})
    return {"format": "ogr3mot-sequence", "version": 1, "scene": "dense",
            "detector": {"name": "dense", "has_velocity": True}, "frames": records}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--detections", type=int, default=20000, help="detections over all frames")
    parser.add_argument("--frames", type=int, default=3, help="frames")
    parser.add_argument("--area", type=float, default=200.0, help="side of the square they fill (m)")
    parser.add_argument("--config", type=Path, default=REPO / "config" / "tracker.yaml", help="pipeline YAML")
    parser.add_argument("--model", type=Path, default=None, help="NMP model (default: the heuristic classifier)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the generated frames")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        sequence = Path(tmp) / "dense.json"
        sequence.write_text(json.dumps(dense_sequence(args.detections, args.frames, args.area, args.seed)))
        timing = Path(tmp) / "timing.json"
        command = ["/usr/bin/time", "-v", str(workspace_binary("ogr3mot_track")), "--config", str(args.config),
                   "--jobs", "1", "--quiet", "--output", str(Path(tmp) / "out.json"), "--timing", str(timing)]
        command += ["--classifier", "nmp", "--model", str(args.model), "--device", "cpu"] if args.model else \
            ["--classifier", "heuristic"]
        run = subprocess.run(command + [str(sequence)], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stderr[-2000:])
            return 1
        peak_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", run.stderr).group(1))
        t = json.loads(timing.read_text())
    classifier = 'nmp ' + args.model.name if args.model else 'heuristic'
    print(f"| {args.detections} detections / {args.frames} frames | {classifier} "
          f"| {peak_kb / 1024:.0f} MB | {t['complete_ms_per_frame']:.1f} ms | {t['detection_nodes_per_frame']:.0f} | "
          f"{t['detection_edges_per_frame']:.0f} | {t['rejected_detections']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
