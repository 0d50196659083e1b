#!/usr/bin/env python3
"""Converts nuScenes detection results (the official submission JSON) plus a nuScenes dataroot
into ogr3mot sequence files, one per scene of the split: keyframes, ego poses, the 7 tracking
classes within the devkit's class ranges, ground truth matched to detections.

Example:
  scripts/convert_nuscenes.py --dataroot /data/nuscenes --version v1.0-trainval --split val \\
      --detections centerpoint_val.json --out data/nuscenes_cp/sequences"""
from __future__ import annotations

import argparse
import contextlib
import io
import sys
from pathlib import Path

from tqdm import tqdm

from ogr3mot_tools.nuscenes_convert import convert_scene, load_detections, split_scenes
from ogr3mot_tools.sequence import write_sequence


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dataroot", type=Path, required=True, help="nuScenes dataroot")
    parser.add_argument("--version", required=True, help="e.g. v1.0-trainval, v1.0-mini")
    parser.add_argument("--split", required=True, help="devkit split or a name from splits.json")
    parser.add_argument("--detections", type=Path, required=True, help="detection results JSON")
    parser.add_argument("--detector", default=None, help="detector name recorded in the files")
    parser.add_argument("--min-score", type=float, default=0.0, help="drop detections below this score")
    parser.add_argument("--out", type=Path, required=True, help="folder for the sequence files")
    args = parser.parse_args()

    from nuscenes import NuScenes
    from nuscenes.eval.common.config import config_factory

    with contextlib.redirect_stdout(io.StringIO()):
        nusc = NuScenes(version=args.version, dataroot=str(args.dataroot), verbose=False)
    class_range = config_factory("tracking_nips_2019").class_range
    detections = load_detections(args.detections)
    args.out.mkdir(parents=True, exist_ok=True)
    scenes = split_scenes(nusc, args.split)
    frames = 0
    for name in tqdm(scenes, desc="converting scenes"):
        sequence = convert_scene(nusc, name, detections, class_range, args.detector or args.detections.stem,
                                 args.min_score)
        write_sequence(sequence, args.out / f"{name}.json")
        frames += len(sequence.frames)
    print(f"{len(scenes)} scenes, {frames} keyframes -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
