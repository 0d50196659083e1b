"""Writes ground truth from sequence files as a dataset in the nuScenes schema (all 13 tables, a
custom splits.json, a map file), so that the official devkit's TrackingEval scores tracks on any
data: KITTI, synthetic scenes, converted nuScenes."""
from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path
from typing import Iterable

import numpy as np

from .sequence import Sequence

# A representative nuScenes category per tracking class (the devkit maps categories back).
CATEGORY_OF_CLASS = {
    "bicycle": "vehicle.bicycle",
    "bus": "vehicle.bus.rigid",
    "car": "vehicle.car",
    "motorcycle": "vehicle.motorcycle",
    "pedestrian": "human.pedestrian.adult",
    "trailer": "vehicle.trailer",
    "truck": "vehicle.truck",
}
LIDAR_SENSOR_TOKEN = "ogr3mot-lidar-top"
LIDAR_CALIBRATION_TOKEN = "ogr3mot-lidar-top-calibration"
MAP_TOKEN = "ogr3mot-map"


def yaw_to_quaternion(yaw: float) -> list[float]:
    """(w, x, y, z) of a rotation by yaw about z."""
    return [math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0)]


def microseconds(timestamp_s: float) -> int:
    return int(round(timestamp_s * 1e6))


def _link(records: list[dict]) -> None:
    for i, record in enumerate(records):
        record["prev"] = records[i - 1]["token"] if i > 0 else ""
        record["next"] = records[i + 1]["token"] if i + 1 < len(records) else ""


def write_nuscenes_dataset(dataroot: str | Path, version: str, sequences: Iterable[Sequence],
                           splits: dict[str, list[str]], location: str = "ogr3mot") -> Path:
    """Writes <dataroot>/<version>/*.json and splits.json; returns the table folder."""
    dataroot = Path(dataroot)
    table_dir = dataroot / version
    table_dir.mkdir(parents=True, exist_ok=True)
    (dataroot / "maps").mkdir(exist_ok=True)

    categories = [{"token": f"category-{name}", "name": name, "description": name, "index": i}
                  for i, name in enumerate(sorted(CATEGORY_OF_CLASS.values()))]
    category_token = {c["name"]: c["token"] for c in categories}
    tables: dict[str, list[dict]] = {name: [] for name in (
        "attribute", "ego_pose", "instance", "log", "sample", "sample_data", "sample_annotation",
        "scene")}
    tables["category"] = categories
    tables["visibility"] = [{"token": str(level), "level": name, "description": name}
                            for level, name in enumerate(["v0-40", "v40-60", "v60-80", "v80-100"], 1)]
    tables["sensor"] = [{"token": LIDAR_SENSOR_TOKEN, "channel": "LIDAR_TOP", "modality": "lidar"}]
    tables["calibrated_sensor"] = [{"token": LIDAR_CALIBRATION_TOKEN, "sensor_token": LIDAR_SENSOR_TOKEN,
                                    "translation": [0.0, 0.0, 0.0], "rotation": [1.0, 0.0, 0.0, 0.0],
                                    "camera_intrinsic": []}]

    scene_names = []
    for sequence in sequences:
        scene_names.append(sequence.scene)
        log_token = f"log-{sequence.scene}"
        tables["log"].append({"token": log_token, "logfile": sequence.scene, "vehicle": "ogr3mot",
                              "date_captured": "2026-01-01", "location": location})
        samples, sample_datas = [], []
        annotations_of_instance: dict[str, list[dict]] = defaultdict(list)
        class_of_instance: dict[str, str] = {}
        for frame in sequence.frames:
            time_us = microseconds(frame.timestamp)
            samples.append({"token": frame.sample_token, "timestamp": time_us,
                            "scene_token": f"scene-{sequence.scene}"})
            pose_token = f"{frame.sample_token}-ego"
            tables["ego_pose"].append({"token": pose_token, "timestamp": time_us,
                                       "translation": list(frame.ego_translation),
                                       "rotation": list(frame.ego_rotation)})
            sample_datas.append({
                "token": f"{frame.sample_token}-lidar", "sample_token": frame.sample_token,
                "ego_pose_token": pose_token, "calibrated_sensor_token": LIDAR_CALIBRATION_TOKEN,
                "timestamp": time_us, "fileformat": "pcd", "is_key_frame": True, "height": 0,
                "width": 0, "filename": f"samples/LIDAR_TOP/{frame.sample_token}.pcd.bin"})
            for truth in frame.ground_truth:
                class_of_instance.setdefault(truth.instance, truth.object_class)
                annotations_of_instance[truth.instance].append({
                    "token": f"{frame.sample_token}-{truth.instance}",
                    "sample_token": frame.sample_token, "instance_token": truth.instance,
                    "visibility_token": "4", "attribute_tokens": [],
                    "translation": list(truth.box.translation), "size": list(truth.box.size),
                    "rotation": yaw_to_quaternion(truth.box.yaw),
                    "num_lidar_pts": 1, "num_radar_pts": 0})
        _link(samples)
        _link(sample_datas)
        tables["sample"] += samples
        tables["sample_data"] += sample_datas
        for instance, instance_annotations in annotations_of_instance.items():
            _link(instance_annotations)
            tables["sample_annotation"] += instance_annotations
            tables["instance"].append({
                "token": instance,
                "category_token": category_token[CATEGORY_OF_CLASS[class_of_instance[instance]]],
                "nbr_annotations": len(instance_annotations),
                "first_annotation_token": instance_annotations[0]["token"],
                "last_annotation_token": instance_annotations[-1]["token"]})
        tables["scene"].append({
            "token": f"scene-{sequence.scene}", "name": sequence.scene, "description": "",
            "log_token": log_token, "nbr_samples": len(samples),
            "first_sample_token": samples[0]["token"] if samples else "",
            "last_sample_token": samples[-1]["token"] if samples else ""})

    map_file = f"maps/{MAP_TOKEN}.png"
    import matplotlib.pyplot as plt  # the devkit only needs the file to exist

    plt.imsave(dataroot / map_file, np.zeros((1, 1, 3)))
    tables["map"] = [{"token": MAP_TOKEN, "log_tokens": [log["token"] for log in tables["log"]],
                      "category": "semantic_prior", "filename": map_file}]
    for name, records in tables.items():
        with open(table_dir / f"{name}.json", "w") as f:
            json.dump(records, f)
    unknown = {scene for names in splits.values() for scene in names} - set(scene_names)
    if unknown:
        raise ValueError(f"splits name scenes that were not written: {sorted(unknown)}")
    with open(table_dir / "splits.json", "w") as f:
        json.dump(splits, f, indent=1)
    return table_dir


def write_detection_results(path: str | Path, sequences: Iterable[Sequence]) -> None:
    """The sequences' detections as a nuScenes detection submission (every sample a key)."""
    results = {}
    for sequence in sequences:
        for frame in sequence.frames:
            results[frame.sample_token] = [{
                "sample_token": frame.sample_token, "translation": list(d.box.translation),
                "size": list(d.box.size), "rotation": yaw_to_quaternion(d.box.yaw),
                "velocity": list(d.velocity) if d.velocity is not None else [0.0, 0.0],
                "detection_name": d.object_class, "detection_score": d.score, "attribute_name": ""}
                for d in frame.detections]
    with open(path, "w") as f:
        json.dump({"meta": {"use_camera": False, "use_lidar": True, "use_radar": False, "use_map": False,
                            "use_external": False}, "results": results}, f)
