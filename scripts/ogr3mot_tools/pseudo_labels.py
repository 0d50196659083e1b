"""Pseudo ground truth for sequences without labels: a tracker's confident tracks stand in for
the objects, and detections are matched to them exactly as to real labels (matching.py), so the
training graph generator treats the sequence like a labelled one (self-training on more data of
the same detector). Detections the tracker was unsure of (taken by one of its other tracks, or
scored high by the detector and taken by none) belong to objects named IGNORED_PREFIX...: they
stay in the training graphs, but training leaves them and their edges out of the loss."""
from __future__ import annotations

import math
from collections import defaultdict

from .matching import match_detections
from .sequence import Box, GroundTruth, Sequence

IGNORED_PREFIX = "ignored:"


def quaternion_to_yaw(rotation: list[float]) -> float:
    """Yaw about z of a (w, x, y, z) rotation."""
    w, x, y, z = rotation
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def confirmed_tracks(results: dict[str, list[dict]]) -> dict[str, list[dict]]:
    """The confirmed boxes of every track, by tracking_id."""
    tracks: dict[str, list[dict]] = defaultdict(list)
    for boxes in results.values():
        for box in boxes:
            if box.get("confirmed", True):
                tracks[str(box["tracking_id"])].append(box)
    return dict(tracks)


def is_confident(boxes: list[dict], min_boxes: int, min_score: float) -> bool:
    return len(boxes) >= min_boxes and sum(b["tracking_score"] for b in boxes) / len(boxes) >= min_score


def confident_tracks(results: dict[str, list[dict]], min_boxes: int, min_score: float) -> dict[str, list[dict]]:
    """The confirmed boxes of every track with at least min_boxes of them whose mean
    tracking_score is at least min_score, by tracking_id."""
    return {track_id: boxes for track_id, boxes in confirmed_tracks(results).items()
            if is_confident(boxes, min_boxes, min_score)}


def doubtful_tracks(results: dict[str, list[dict]], min_boxes: int, min_score: float) -> dict[str, list[dict]]:
    """The confirmed tracks that confident_tracks leaves out."""
    return {track_id: boxes for track_id, boxes in confirmed_tracks(results).items()
            if not is_confident(boxes, min_boxes, min_score)}


def boxes_by_sample(tracks: dict[str, list[dict]], prefix: str) -> dict[str, list[GroundTruth]]:
    truth_of_sample: dict[str, list[GroundTruth]] = defaultdict(list)
    for track_id, boxes in tracks.items():
        for box in boxes:
            truth_of_sample[box["sample_token"]].append(GroundTruth(
                instance=f"{prefix}{track_id}", object_class=box["tracking_name"],
                box=Box(tuple(box["translation"]), tuple(box["size"]), quaternion_to_yaw(box["rotation"]))))
    return truth_of_sample


def label_sequence(sequence: Sequence, tracks: dict[str, list[dict]],
                   doubtful: dict[str, list[dict]] | None = None, doubt_score: float | None = None) -> int:
    """Replaces the sequence's ground truth by the tracks' boxes and matches its detections to
    them; the other detections that match a doubtful track, or score at least doubt_score, are
    marked ignored (IGNORED_PREFIX instances, one per doubtful track or per detection). Returns
    the number of detections matched to the tracks."""
    truth_of_sample = boxes_by_sample(tracks, "pseudo-")
    doubt_of_sample = boxes_by_sample(doubtful or {}, IGNORED_PREFIX)
    matched = 0
    for frame_index, frame in enumerate(sequence.frames):
        frame.ground_truth = truth_of_sample.get(frame.sample_token, [])
        for detection in frame.detections:
            detection.gt_instance = None
        match_detections(frame.detections, frame.ground_truth)
        matched += sum(d.gt_instance is not None for d in frame.detections)
        rest = [d for d in frame.detections if d.gt_instance is None]
        match_detections(rest, doubt_of_sample.get(frame.sample_token, []))
        for k, detection in enumerate(rest):
            if detection.gt_instance is None and doubt_score is not None and detection.score >= doubt_score:
                detection.gt_instance = f"{IGNORED_PREFIX}{frame_index}-{k}"
    return matched
