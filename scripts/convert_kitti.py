#!/usr/bin/env python3
"""Converts KITTI tracking (label_02/, pointrcnn_det/) into ogr3mot sequence files plus the same
ground truth as a nuScenes-schema dataset that the official devkit evaluates.

Example (the documented AB3DMOT split; KITTI_ROOT holds label_02/ and pointrcnn_det/):
  scripts/convert_kitti.py --root $KITTI_ROOT --out data/kitti \\
      --split kitti_train --split kitti_val
writes data/kitti/sequences/<seq>.json and data/kitti/nuscenes/v1.0-kitti/*.json (+ splits.json)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tqdm import tqdm

from ogr3mot_tools.kitti import SPLITS, convert_sequence
from ogr3mot_tools.nuscenes_schema import write_nuscenes_dataset
from ogr3mot_tools.sequence import write_sequence


def parse_split(text: str) -> tuple[str, list[str]]:
    if "=" in text:
        name, sequences = text.split("=", 1)
        return name, [s.strip() for s in sequences.split(",") if s.strip()]
    if text not in SPLITS:
        raise argparse.ArgumentTypeError(
            f"unknown split '{text}': use one of {sorted(SPLITS)} or NAME=SEQ,SEQ,...")
    return text, SPLITS[text]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", type=Path, required=True,
                        help="KITTI-like root with label_02/ and pointrcnn_det/")
    parser.add_argument("--out", type=Path, required=True,
                        help="output folder: sequences/ and nuscenes/ are written inside")
    parser.add_argument("--split", action="append", type=parse_split, required=True,
                        help="a split to write: kitti_train, kitti_val (the documented split) or "
                             "NAME=SEQ,SEQ,... (repeatable)")
    parser.add_argument("--version", default="v1.0-kitti", help="nuScenes version folder name")
    parser.add_argument("--detections", default="val", choices=["val", "test"],
                        help="which PointRCNN folders to read (val covers the training sequences; "
                             "test the testing ones, which have no labels)")
    args = parser.parse_args()

    splits = dict(args.split)
    names = sorted({s for sequences in splits.values() for s in sequences})
    sequence_dir = args.out / "sequences"
    sequence_dir.mkdir(parents=True, exist_ok=True)
    sequences = []
    for name in tqdm(names, desc="converting KITTI sequences"):
        sequence = convert_sequence(args.root, name, args.detections)
        write_sequence(sequence, sequence_dir / f"{name}.json")
        sequences.append(sequence)
    table_dir = write_nuscenes_dataset(args.out / "nuscenes", args.version, sequences, splits)
    detections = sum(len(f.detections) for s in sequences for f in s.frames)
    matched = sum(d.gt_instance is not None for s in sequences for f in s.frames for d in f.detections)
    print(f"{len(sequences)} sequences, {sum(len(s.frames) for s in sequences)} frames, "
          f"{detections} detections ({matched} matched to ground truth) -> {sequence_dir}, {table_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
