#!/usr/bin/env python3
"""Writes the ground truth of sequence files as a nuScenes-schema dataset (13 tables, splits.json,
map) that the official devkit evaluates, with all given scenes in one split.

Example:
  scripts/sequences_to_nuscenes.py data/demo/sequences/*.json --dataroot /tmp/demo_gt \\
      --version v1.0-demo --split demo"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ogr3mot_tools.nuscenes_schema import write_nuscenes_dataset
from ogr3mot_tools.sequence import read_sequence


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sequences", nargs="+", type=Path, help="sequence files with ground truth")
    parser.add_argument("--dataroot", type=Path, required=True, help="dataset root to write")
    parser.add_argument("--version", required=True, help="table folder name, e.g. v1.0-demo")
    parser.add_argument("--split", required=True, help="split name holding all the scenes")
    args = parser.parse_args()
    sequences = [read_sequence(p) for p in args.sequences]
    table_dir = write_nuscenes_dataset(args.dataroot, args.version, sequences,
                                       {args.split: [s.scene for s in sequences]})
    print(f"{len(sequences)} scenes -> {table_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
