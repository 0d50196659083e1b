#!/usr/bin/env python3
"""Generates seeded synthetic scenes (docs/synthetic.md): sequence files with ground truth and
detections, the same ground truth as a nuScenes-schema dataset for the devkit, and the
detections as a nuScenes detection results JSON (the input of scripts/convert_nuscenes.py).

Example: 20 scenes at 2 Hz, the first 14 for training:
  scripts/generate_synthetic.py --scenes 20 --val 6 --out data/synthetic"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ogr3mot_tools.nuscenes_schema import write_detection_results, write_nuscenes_dataset
from ogr3mot_tools.sequence import write_sequence
from ogr3mot_tools.synthetic import (HELD_OUT_PROFILES, DetectorModel, SceneConfig, generate_scene,
                                     randomised_detector)

# Stream of the per-scene detector draw under --detector-profile randomised, apart from the
# scene's own seed so the world of scene i is the same under every profile.
RANDOMISATION_STREAM = 7


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, required=True, help="output folder (sequences/, nuscenes/)")
    parser.add_argument("--scenes", type=int, default=20, help="number of scenes")
    parser.add_argument("--val", type=int, default=6, help="how many of them (the last) form the val split")
    parser.add_argument("--seed", type=int, default=0, help="seed of the first scene (scene i uses seed + i)")
    parser.add_argument("--duration", type=float, default=20.0, help="scene length (s)")
    parser.add_argument("--rate", type=float, default=2.0, help="frame rate (Hz); nuScenes keyframes are 2 Hz")
    parser.add_argument("--objects", type=int, default=40, help="objects per scene")
    parser.add_argument("--version", default="v1.0-synthetic", help="nuScenes version folder name")
    parser.add_argument("--detector-profile", default="default", choices=["default", "randomised", *HELD_OUT_PROFILES],
                        help="the detector model: default; randomised (a detector drawn per scene from the "
                             "training range, for training sets); or a held-out profile for evaluation only "
                             "(docs/synthetic.md; never train or choose on one)")
    args = parser.parse_args()
    if not 0 <= args.val <= args.scenes:
        parser.error("--val must be between 0 and --scenes")

    (args.out / "sequences").mkdir(parents=True, exist_ok=True)
    scenes, detectors = [], {}
    for i in tqdm(range(args.scenes), desc="generating scenes"):
        seed = args.seed + i
        if args.detector_profile == "randomised":
            detector = randomised_detector(np.random.default_rng((seed, RANDOMISATION_STREAM)))
        else:
            detector = HELD_OUT_PROFILES.get(args.detector_profile, DetectorModel())
        config = SceneConfig(duration_s=args.duration, rate_hz=args.rate, objects=args.objects, detector=detector)
        scene = generate_scene(f"synth-{seed:04d}", seed, config)
        write_sequence(scene, args.out / "sequences" / f"{scene.scene}.json")
        scenes.append(scene)
        detectors[scene.scene] = asdict(detector)
    if args.detector_profile == "randomised":  # what each scene's detector was, for the reader
        (args.out / "detectors.json").write_text(json.dumps(detectors, indent=1))
    names = [s.scene for s in scenes]
    splits = {"synthetic_train": names[:args.scenes - args.val], "synthetic_val": names[args.scenes - args.val:]}
    write_nuscenes_dataset(args.out / "nuscenes", args.version, scenes, splits)
    write_detection_results(args.out / "detections.json", scenes)
    detections = sum(len(f.detections) for s in scenes for f in s.frames)
    frames = sum(len(s.frames) for s in scenes)
    print(f"{len(scenes)} scenes, {frames} frames, {detections / max(frames, 1):.1f} detections per frame "
          f"-> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
