"""nuScenes tracking results (submission format) from Python trackers."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Iterable

from .nuscenes_schema import yaw_to_quaternion
from .sequence import Box

MAX_BOXES_PER_SAMPLE = 500  # the devkit's limit


def result_box(sample_token: str, tracking_id: str, box: Box, velocity: tuple[float, float],
               tracking_name: str, score: float) -> dict:
    return {"sample_token": sample_token, "translation": list(box.translation), "size": list(box.size),
            "rotation": yaw_to_quaternion(box.yaw), "velocity": [float(velocity[0]), float(velocity[1])],
            "tracking_id": tracking_id, "tracking_name": tracking_name,
            "tracking_score": float(score)}


def write_results(path: str | Path, samples: Iterable[tuple[str, list[dict]]]) -> int:
    """Writes every (sample_token, boxes) pair, keeping the 500 best-scored boxes of a sample."""
    results = {}
    for token, boxes in samples:
        results[token] = sorted(boxes, key=lambda b: -b["tracking_score"])[:MAX_BOXES_PER_SAMPLE]
    with open(path, "w") as f:
        json.dump({"meta": {"use_camera": False, "use_lidar": True, "use_radar": False,
                            "use_map": False, "use_external": False}, "results": results}, f)
    return len(results)
