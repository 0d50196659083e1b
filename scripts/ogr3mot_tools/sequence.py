"""The ogr3mot sequence format (docs/data_format.md): one scene per JSON file, frames in time
order, detections and ground truth in the world (tracking) frame, sizes (width, length, height).

Readers raise SequenceFormatError naming the file and the record; the C++ reader
(include/ogr3mot/sequence_io.h) accepts exactly the same files."""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

FORMAT_NAME = "ogr3mot-sequence"
FORMAT_VERSION = 1
TRACKING_CLASSES = ("bicycle", "bus", "car", "motorcycle", "pedestrian", "trailer", "truck")


class SequenceFormatError(ValueError):
    """A sequence file that cannot be used; the message names the file and the record."""


@dataclass
class Box:
    translation: tuple[float, float, float]
    size: tuple[float, float, float]  # width, length, height
    yaw: float


@dataclass
class Detection:
    box: Box
    object_class: str
    score: float
    velocity: Optional[tuple[float, float]] = None
    gt_instance: Optional[str] = None


@dataclass
class GroundTruth:
    instance: str
    box: Box
    object_class: str
    velocity: Optional[tuple[float, float]] = None


@dataclass
class Frame:
    sample_token: str
    timestamp: float
    ego_translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    ego_rotation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)  # w x y z
    detections: list[Detection] = field(default_factory=list)
    ground_truth: list[GroundTruth] = field(default_factory=list)


@dataclass
class Sequence:
    scene: str
    detector: str
    detector_has_velocity: bool
    frames: list[Frame] = field(default_factory=list)


class _Record:
    """Typed access to one JSON object with errors as '<file>: <record>: <problem>'."""

    def __init__(self, path: str, name: str, value: Any) -> None:
        self.path, self.name, self.value = path, name, value
        if not isinstance(value, dict):
            self.fail("must be an object")

    def fail(self, problem: str) -> None:
        raise SequenceFormatError(f"{self.path}: {self.name}: {problem}")

    def field(self, key: str) -> Any:
        if key not in self.value:
            self.fail(f"missing field '{key}'")
        return self.value[key]

    def present(self, key: str) -> bool:
        return self.value.get(key) is not None

    def number(self, key: str) -> float:
        value = self.field(key)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(f"'{key}' must be a number")
        if not math.isfinite(value):
            self.fail(f"'{key}' must be finite")
        return float(value)

    def text(self, key: str) -> str:
        value = self.field(key)
        if not isinstance(value, str):
            self.fail(f"'{key}' must be a string")
        return value

    def vector(self, key: str, n: int) -> tuple[float, ...]:
        value = self.field(key)
        if not isinstance(value, list) or len(value) != n:
            self.fail(f"'{key}' must be a list of {n} numbers")
        for x in value:
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                self.fail(f"'{key}' must hold finite numbers")
        return tuple(float(x) for x in value)

    def object_class(self, key: str) -> str:
        name = self.text(key)
        if name not in TRACKING_CLASSES:
            self.fail(f"unknown class '{name}' (expected one of {', '.join(TRACKING_CLASSES)})")
        return name

    def box(self) -> Box:
        size = self.vector("size", 3)
        if min(size) <= 0:
            self.fail("'size' must be positive (width, length, height)")
        return Box(self.vector("translation", 3), size, self.number("yaw"))  # type: ignore[arg-type]


def _reject_constant(name: str) -> None:
    raise ValueError(f"{name} is not valid JSON")


def read_sequence(path: str | Path) -> Sequence:
    path = str(path)
    try:
        with open(path) as f:
            root = json.load(f, parse_constant=_reject_constant)
    except OSError as error:
        raise SequenceFormatError(f"{path}: cannot open the sequence file ({error})") from error
    except ValueError as error:
        raise SequenceFormatError(f"{path}: not valid JSON: {error}") from error
    top = _Record(path, "top level", root)
    if top.text("format") != FORMAT_NAME:
        top.fail(f"'format' must be '{FORMAT_NAME}'")
    if top.number("version") != FORMAT_VERSION:
        top.fail(f"unsupported 'version' (this reader knows version {FORMAT_VERSION})")
    detector = _Record(path, "detector", top.field("detector"))
    has_velocity = detector.field("has_velocity")
    if not isinstance(has_velocity, bool):
        detector.fail("'has_velocity' must be true or false")
    sequence = Sequence(top.text("scene"), detector.text("name"), has_velocity)
    frames = top.field("frames")
    if not isinstance(frames, list):
        top.fail("'frames' must be a list")
    last_timestamp = -math.inf
    sample_tokens: set = set()
    for f, raw in enumerate(frames):
        record = _Record(path, f"frames[{f}]", raw)
        frame = Frame(record.text("sample_token"), record.number("timestamp"))
        if frame.sample_token in sample_tokens:
            record.fail(f"sample_token '{frame.sample_token}' appears twice")
        sample_tokens.add(frame.sample_token)
        if frame.timestamp <= last_timestamp:
            record.fail("timestamps must increase")
        last_timestamp = frame.timestamp
        pose = _Record(path, f"frames[{f}].ego_pose", record.field("ego_pose"))
        frame.ego_translation = pose.vector("translation", 3)  # type: ignore[assignment]
        frame.ego_rotation = pose.vector("rotation", 4)  # type: ignore[assignment]
        detections = record.field("detections")
        if not isinstance(detections, list):
            record.fail("'detections' must be a list")
        for d, raw_detection in enumerate(detections):
            r = _Record(path, f"frames[{f}].detections[{d}]", raw_detection)
            score = r.number("score")
            if not 0.0 <= score <= 1.0:
                r.fail("'score' must be in [0, 1]")
            frame.detections.append(Detection(
                r.box(), r.object_class("class"), score,
                r.vector("velocity", 2) if r.present("velocity") else None,  # type: ignore[arg-type]
                r.text("gt_instance") if r.present("gt_instance") else None))
        for g, raw_truth in enumerate(raw.get("ground_truth") or []):
            r = _Record(path, f"frames[{f}].ground_truth[{g}]", raw_truth)
            frame.ground_truth.append(GroundTruth(
                r.text("instance"), r.box(), r.object_class("class"),
                r.vector("velocity", 2) if r.present("velocity") else None))  # type: ignore[arg-type]
        sequence.frames.append(frame)
    return sequence


def _box_json(box: Box) -> dict[str, Any]:
    return {"translation": list(box.translation), "size": list(box.size), "yaw": box.yaw}


def sequence_to_json(sequence: Sequence) -> dict[str, Any]:
    frames = []
    for frame in sequence.frames:
        detections = [{**_box_json(d.box), "class": d.object_class, "score": d.score,
                       "velocity": list(d.velocity) if d.velocity is not None else None,
                       "gt_instance": d.gt_instance} for d in frame.detections]
        truth = [{**_box_json(g.box), "instance": g.instance, "class": g.object_class,
                  "velocity": list(g.velocity) if g.velocity is not None else None}
                 for g in frame.ground_truth]
        frames.append({"sample_token": frame.sample_token, "timestamp": frame.timestamp,
                       "ego_pose": {"translation": list(frame.ego_translation),
                                    "rotation": list(frame.ego_rotation)},
                       "detections": detections, "ground_truth": truth})
    return {"format": FORMAT_NAME, "version": FORMAT_VERSION, "scene": sequence.scene,
            "detector": {"name": sequence.detector,
                         "has_velocity": sequence.detector_has_velocity},
            "frames": frames}


def write_sequence(sequence: Sequence, path: str | Path) -> None:
    with open(path, "w") as f:
        json.dump(sequence_to_json(sequence), f, allow_nan=False)
