"""Pseudo ground truth for sequences without labels: a tracker's confident tracks stand in for
the objects, and detections are matched to them exactly as to real labels (matching.py), so the
training graph generator treats the sequence like a labelled one (self-training on more data of
the same detector)."""
from __future__ import annotations

import math
from collections import defaultdict

from .matching import match_detections
from .sequence import Box, GroundTruth, Sequence


def quaternion_to_yaw(rotation: list[float]) -> float:
    """Yaw about z of a (w, x, y, z) rotation."""
    w, x, y, z = rotation
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def confident_tracks(results: dict[str, list[dict]], min_boxes: int, min_score: float) -> dict[str, list[dict]]:
    """The confirmed boxes of every track with at least min_boxes of them whose mean
    tracking_score is at least min_score, by tracking_id."""
    tracks: dict[str, list[dict]] = defaultdict(list)
    for boxes in results.values():
        for box in boxes:
            if box.get("confirmed", True):
                tracks[str(box["tracking_id"])].append(box)
    return {track_id: boxes for track_id, boxes in tracks.items()
            if len(boxes) >= min_boxes and sum(b["tracking_score"] for b in boxes) / len(boxes) >= min_score}


def label_sequence(sequence: Sequence, tracks: dict[str, list[dict]]) -> int:
    """Replaces the sequence's ground truth by the tracks' boxes and matches its detections to
    them; returns the number of matched detections."""
    truth_of_sample: dict[str, list[GroundTruth]] = defaultdict(list)
    for track_id, boxes in tracks.items():
        for box in boxes:
            truth_of_sample[box["sample_token"]].append(GroundTruth(
                instance=f"pseudo-{track_id}", object_class=box["tracking_name"],
                box=Box(tuple(box["translation"]), tuple(box["size"]), quaternion_to_yaw(box["rotation"]))))
    matched = 0
    for frame in sequence.frames:
        frame.ground_truth = truth_of_sample.get(frame.sample_token, [])
        for detection in frame.detections:
            detection.gt_instance = None
        match_detections(frame.detections, frame.ground_truth)
        matched += sum(d.gt_instance is not None for d in frame.detections)
    return matched
