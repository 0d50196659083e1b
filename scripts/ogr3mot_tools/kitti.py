"""KITTI tracking (label_02 ground truth, PointRCNN detections) -> ogr3mot sequences.

Boxes go from KITTI's camera frame (x right, y down, z forward, centre at the box bottom) to a
z-up frame (x forward, y left, z up, centre in the box middle); there are no ego poses, so each
frame is tracked in its own camera frame (identity ego pose), as AB3DMOT does."""
from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from .matching import match_detections
from .sequence import Box, Detection, Frame, GroundTruth, Sequence

FRAME_PERIOD_S = 0.1  # KITTI runs at 10 Hz
CLASS_OF_KITTI_TYPE = {"Car": "car", "Pedestrian": "pedestrian", "Cyclist": "bicycle"}
CLASS_OF_POINTRCNN_ID = {1: "pedestrian", 2: "car", 3: "bicycle"}
# The AB3DMOT split restricted to the 17 training sequences that have labels here.
SPLITS = {
    "kitti_train": ["0000", "0002", "0003", "0004", "0005", "0007", "0009", "0017", "0020"],
    "kitti_val": ["0001", "0006", "0008", "0010", "0012", "0013", "0014", "0015"],
}


class KittiFormatError(ValueError):
    """A KITTI file that cannot be read; the message names the file and the line."""


def wrap_angle(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def camera_box_to_z_up(h: float, w: float, l: float, x: float, y: float, z: float,
                       rotation_y: float) -> Box:
    """KITTI camera box -> z-up box: (x, y, z)_up = (z, -x, -y)_cam, centre raised by h/2, and
    the heading (cos ry, 0, -sin ry)_cam becomes yaw = -ry - pi/2."""
    return Box((z, -x, -(y - h / 2.0)), (w, l, h), wrap_angle(-rotation_y - math.pi / 2.0))


def score_to_unit(raw_score: float) -> float:
    """PointRCNN scores are logits (about -0.85 to 15.6): the logistic function maps them to
    (0, 1) and keeps their order."""
    return 1.0 / (1.0 + math.exp(-raw_score))


@dataclass
class _LabelledBox:
    instance: str
    object_class: str
    box: Box


def _read_rows(path: Path, separator: str | None, min_fields: int) -> list[tuple[int, list[str]]]:
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            fields = line.split(separator)
            if len(fields) < min_fields:
                raise KittiFormatError(f"{path}:{number}: expected {min_fields} fields, got {len(fields)}")
            rows.append((number, [x.strip() for x in fields]))
    return rows


def _floats(path: Path, number: int, fields: list[str]) -> list[float]:
    try:
        values = [float(x) for x in fields]
    except ValueError as error:
        raise KittiFormatError(f"{path}:{number}: {error}") from error
    if not all(math.isfinite(v) for v in values):
        raise KittiFormatError(f"{path}:{number}: non-finite number")
    return values


def read_labels(path: Path, sequence: str) -> dict[int, list[_LabelledBox]]:
    """label_02: frame track_id type truncated occluded alpha x1 y1 x2 y2 h w l x y z rotation_y."""
    labels: dict[int, list[_LabelledBox]] = defaultdict(list)
    for number, f in _read_rows(path, None, 17):
        object_class = CLASS_OF_KITTI_TYPE.get(f[2])
        if object_class is None:
            continue  # Van, Truck, Tram, Misc, Person, DontCare are not tracked
        h, w, l, x, y, z, ry = _floats(path, number, f[10:17])
        labels[int(f[0])].append(_LabelledBox(f"kitti-{sequence}-{int(f[1])}", object_class,
                                              camera_box_to_z_up(h, w, l, x, y, z, ry)))
    return labels


def read_pointrcnn(paths: list[Path]) -> dict[int, list[Detection]]:
    """frame,type(1=Pedestrian,2=Car,3=Cyclist),x1,y1,x2,y2,score,h,w,l,x,y,z,rot_y,alpha."""
    detections: dict[int, list[Detection]] = defaultdict(list)
    for path in paths:
        for number, f in _read_rows(path, ",", 15):
            type_id = int(float(f[1]))
            if type_id not in CLASS_OF_POINTRCNN_ID:
                raise KittiFormatError(f"{path}:{number}: unknown PointRCNN type {f[1]}")
            score, h, w, l, x, y, z, ry = _floats(path, number, f[6:14])
            detections[int(f[0])].append(Detection(camera_box_to_z_up(h, w, l, x, y, z, ry),
                                                   CLASS_OF_POINTRCNN_ID[type_id], score_to_unit(score)))
    return detections


def _velocities(labels: dict[int, list[_LabelledBox]]) -> dict[tuple[int, str], tuple[float, float]]:
    """Ground-truth velocity per (frame, instance) from neighbouring frames' positions."""
    track: dict[str, dict[int, Box]] = defaultdict(dict)
    for frame, boxes in labels.items():
        for b in boxes:
            track[b.instance][frame] = b.box
    velocity = {}
    for instance, boxes in track.items():
        for frame, box in boxes.items():
            before, after = boxes.get(frame - 1, box), boxes.get(frame + 1, box)
            span = ((frame + 1 if frame + 1 in boxes else frame)
                    - (frame - 1 if frame - 1 in boxes else frame)) * FRAME_PERIOD_S
            if span > 0:
                velocity[(frame, instance)] = ((after.translation[0] - before.translation[0]) / span,
                                               (after.translation[1] - before.translation[1]) / span)
    return velocity


def sample_token(sequence: str, frame: int) -> str:
    return f"kitti-{sequence}-{frame:06d}"


def convert_sequence(root: Path, sequence: str, detection_split: str = "val") -> Sequence:
    """One KITTI tracking sequence -> a Sequence with matched detections and ground truth."""
    # label_02 holds the *training* sequences' labels: a testing sequence of the same number is
    # another drive and has none.
    label_path = root / "label_02" / f"{sequence}.txt"
    labels = read_labels(label_path, sequence) if detection_split == "val" and label_path.exists() else {}
    detection_paths = [root / "pointrcnn_det" / f"pointrcnn_{kind}_{detection_split}" / f"{sequence}.txt"
                       for kind in ("Car", "Pedestrian", "Cyclist")]
    missing = [str(p) for p in detection_paths if not p.exists()]
    if missing:
        raise KittiFormatError(f"missing PointRCNN detection files: {', '.join(missing)}")
    detections = read_pointrcnn(detection_paths)
    velocity = _velocities(labels)
    num_frames = max([*labels.keys(), *detections.keys(), -1]) + 1
    result = Sequence(scene=sequence, detector="pointrcnn", detector_has_velocity=False)
    for frame in range(num_frames):
        truth = labels.get(frame, [])
        frame_detections = detections.get(frame, [])
        match_detections(frame_detections, truth)
        result.frames.append(Frame(
            sample_token=sample_token(sequence, frame), timestamp=frame * FRAME_PERIOD_S,
            detections=frame_detections,
            ground_truth=[GroundTruth(t.instance, t.box, t.object_class, velocity.get((frame, t.instance)))
                          for t in truth]))
    return result
