"""nuScenes detection results + a nuScenes dataroot (through the devkit) -> ogr3mot sequences in
the paper's setting: keyframes (2 Hz), the 7 tracking classes, the devkit's class ranges, world
frame with ego poses, ground truth matched to detections for training labels."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .matching import match_detections
from .sequence import TRACKING_CLASSES, Box, Detection, Frame, GroundTruth, Sequence


def quaternion_yaw(q: list[float]) -> float:
    """Yaw of a (w, x, y, z) rotation about z."""
    w, x, y, z = q
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def _velocity(values) -> tuple[float, float] | None:
    if values is None or len(values) < 2 or not all(math.isfinite(float(v)) for v in values[:2]):
        return None
    return float(values[0]), float(values[1])


def split_scenes(nusc, split: str) -> list[str]:
    """Scene names of a devkit split or of a custom split in <dataroot>/<version>/splits.json."""
    from nuscenes.utils.splits import create_splits_scenes, get_scenes_of_custom_split, is_predefined_split

    if is_predefined_split(split_name=split):
        return create_splits_scenes()[split]
    return get_scenes_of_custom_split(split_name=split, nusc=nusc)


def load_detections(path: Path) -> dict[str, list[dict]]:
    with open(path) as f:
        data = json.load(f)
    if "results" not in data or not isinstance(data["results"], dict):
        raise ValueError(f"{path}: not a nuScenes detection submission (no 'results' mapping)")
    return data["results"]


def convert_scene(nusc, scene_name: str, detections: dict[str, list[dict]], class_range: dict[str, float],
                  detector: str, min_score: float = 0.0) -> Sequence:
    from nuscenes.eval.detection.utils import category_to_detection_name

    scene = next(s for s in nusc.scene if s["name"] == scene_name)
    has_velocity = False
    sequence = Sequence(scene=scene_name, detector=detector, detector_has_velocity=False)
    token = scene["first_sample_token"]
    while token:
        sample = nusc.get("sample", token)
        lidar = nusc.get("sample_data", sample["data"]["LIDAR_TOP"])
        pose = nusc.get("ego_pose", lidar["ego_pose_token"])
        ego_xy = np.array(pose["translation"][:2])
        frame = Frame(sample_token=token, timestamp=sample["timestamp"] / 1e6,
                      ego_translation=tuple(pose["translation"]), ego_rotation=tuple(pose["rotation"]))
        for record in detections.get(token, []):
            name = record.get("detection_name")
            if name not in TRACKING_CLASSES or record["detection_score"] < min_score:
                continue  # barrier, traffic_cone, construction_vehicle are not tracked
            if np.linalg.norm(np.array(record["translation"][:2]) - ego_xy) > class_range[name]:
                continue
            velocity = _velocity(record.get("velocity"))
            has_velocity |= velocity is not None
            frame.detections.append(Detection(
                Box(tuple(record["translation"]), tuple(record["size"]), quaternion_yaw(record["rotation"])),
                name, float(record["detection_score"]), velocity))
        for ann_token in sample["anns"]:
            annotation = nusc.get("sample_annotation", ann_token)
            name = category_to_detection_name(annotation["category_name"])
            if name not in TRACKING_CLASSES:
                continue
            frame.ground_truth.append(GroundTruth(
                annotation["instance_token"],
                Box(tuple(annotation["translation"]), tuple(annotation["size"]),
                    quaternion_yaw(annotation["rotation"])),
                name, _velocity(nusc.box_velocity(ann_token))))
        match_detections(frame.detections, frame.ground_truth)
        sequence.frames.append(frame)
        token = sample["next"]
    sequence.detector_has_velocity = has_velocity
    return sequence
