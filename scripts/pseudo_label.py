#!/usr/bin/env python3
"""Writes pseudo-labelled copies of unlabelled sequence files: the confident tracks of a
tracker's results on them (ogr3mot_track --output) become their ground truth, so that
scripts/train.py can train on more data of the same detector (docs/training.md, self-training).

Example (KITTI's testing sequences, tracked by the shipped ensemble):
  scripts/convert_kitti.py --root $KITTI_ROOT --out /tmp/kitti_test --detections test --split kitti_test=0000,...,0028
  ogr3mot_track --config config/kitti_ensemble_nmp.yaml --classifier nmp --model models/kitti_ensemble.pt \\
      --output /tmp/test_results.json /tmp/kitti_test/sequences/*.json
  scripts/pseudo_label.py --results /tmp/test_results.json --out /tmp/pseudo /tmp/kitti_test/sequences/*.json"""
import argparse
import json
import sys
from pathlib import Path

from ogr3mot_tools.pseudo_labels import IGNORED_PREFIX, confident_tracks, doubtful_tracks, label_sequence
from ogr3mot_tools.sequence import read_sequence, write_sequence


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sequences", type=Path, nargs="+", help="sequence files the results were tracked on")
    parser.add_argument("--results", type=Path, required=True, help="nuScenes tracking results of the tracker")
    parser.add_argument("--out", type=Path, required=True, help="folder for the labelled sequence files")
    parser.add_argument("--min-boxes", type=int, default=5, help="confirmed boxes a track needs (default 5)")
    parser.add_argument("--min-score", type=float, default=0.5,
                        help="mean tracking_score a track needs (default 0.5)")
    parser.add_argument("--ignore-doubts", type=float, default=None, metavar="SCORE",
                        help="mark ignored (out of the training loss) the other detections that the "
                             "tracker's other tracks took or that score at least SCORE (default: they "
                             "are negatives)")
    args = parser.parse_args()
    results = json.loads(args.results.read_text())["results"]
    args.out.mkdir(parents=True, exist_ok=True)
    kept = detections = matched = ignored = 0
    for path in args.sequences:
        sequence = read_sequence(path)
        own = {frame.sample_token: results.get(frame.sample_token, []) for frame in sequence.frames}
        tracks = confident_tracks(own, args.min_boxes, args.min_score)
        kept += len(tracks)
        doubtful = doubtful_tracks(own, args.min_boxes, args.min_score) if args.ignore_doubts is not None else None
        matched += label_sequence(sequence, tracks, doubtful, args.ignore_doubts)
        detections += sum(len(frame.detections) for frame in sequence.frames)
        ignored += sum((d.gt_instance or "").startswith(IGNORED_PREFIX) for f in sequence.frames for d in f.detections)
        write_sequence(sequence, args.out / path.name)
    print(f"{len(args.sequences)} sequences, {kept} tracks kept, {matched} of {detections} detections "
          f"labelled, {ignored} ignored -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
