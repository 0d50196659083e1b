#!/usr/bin/env python3
"""Scores nuScenes tracking results against a nuScenes-schema ground truth with the official
devkit (TrackingEval, tracking_nips_2019: AMOTA, AMOTP, MOTA, IDS, FRAG per class and overall)
plus HOTA and IDF1 from trackeval on the same filtered boxes. Writes metrics.json, metrics.md
(a Markdown table) and per_class.png (bar plot) to --out.

Example:
  scripts/evaluate.py --results results.json --dataroot data/kitti/nuscenes \\
      --version v1.0-kitti --split kitti_val --out eval/kitti_val"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ogr3mot_tools.evaluation import evaluate_tracking, markdown_table, write_report


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, required=True, help="nuScenes tracking results JSON")
    parser.add_argument("--dataroot", type=Path, required=True, help="nuScenes-schema dataset root")
    parser.add_argument("--version", required=True, help="table folder under the dataroot, e.g. v1.0-kitti")
    parser.add_argument("--split", required=True,
                        help="split to score: a devkit split or a name from <dataroot>/<version>/splits.json")
    parser.add_argument("--out", type=Path, required=True, help="folder for the reports")
    parser.add_argument("--title", default=None, help="plot title (default: the results file name)")
    parser.add_argument("--verbose", action="store_true", help="show the devkit's own output")
    parser.add_argument("--confirmed-only", action="store_true",
                        help="score only boxes whose 'confirmed' key is not false (what the tracker nodelet "
                             "publishes by default; docs/ros.md)")
    args = parser.parse_args()

    metrics = evaluate_tracking(args.results, args.dataroot, args.version, args.split, args.out,
                                verbose=args.verbose, confirmed_only=args.confirmed_only)
    write_report(metrics, args.out, args.title or args.results.stem)
    print(markdown_table(metrics), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
