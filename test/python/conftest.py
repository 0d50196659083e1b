"""pytest set-up: small fixtures are made here; the project's tools (ogr3mot_tools) are the
package that scripts/setup.sh installs into the venv."""
from __future__ import annotations

import math
import os
from pathlib import Path

import pytest
from ogr3mot_tools.sequence import Box, Detection, Frame, GroundTruth, Sequence

REPO_ROOT = Path(__file__).resolve().parents[2]


def linear_scene(name: str, num_frames: int = 20, period: float = 0.5, num_objects: int = 3,
                 with_detections: bool = True) -> Sequence:
    """Cars driving straight in parallel lanes, detected exactly, with ground-truth ids."""
    sequence = Sequence(scene=name, detector="exact", detector_has_velocity=True)
    for k in range(num_frames):
        t = k * period
        frame = Frame(sample_token=f"{name}-{k:06d}", timestamp=t)
        for n in range(num_objects):
            speed = 1.0 + n
            box = Box((10.0 + speed * t, 4.0 * n - 4.0, 0.8), (1.9, 4.5, 1.6), 0.0)
            instance = f"{name}-obj{n}"
            frame.ground_truth.append(GroundTruth(instance, box, "car", (speed, 0.0)))
            if with_detections:
                frame.detections.append(Detection(box, "car", 0.9 - 0.1 * n, (speed, 0.0), instance))
        sequence.frames.append(frame)
    return sequence


def ogr3mot_binary() -> Path:
    """The CLI built by scripts/test.sh (OGR3MOT_DEVEL points at the workspace's devel space)."""
    devel = os.environ.get("OGR3MOT_DEVEL")
    if not devel:
        raise RuntimeError("OGR3MOT_DEVEL is not set: run the Python tests through scripts/test.sh")
    binary = Path(devel) / "lib" / "ogr3mot" / "ogr3mot_track"
    if not binary.exists():
        raise RuntimeError(f"{binary} does not exist: build the workspace first (scripts/test.sh)")
    return binary


@pytest.fixture
def scene() -> Sequence:
    return linear_scene("scene-a")


def yaw_close(a: float, b: float) -> bool:
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi) < 1e-9
