"""Seeded synthetic driving scenes in the paper's setting (nuScenes-like: 7 classes, detector
velocities, 2 Hz keyframes by default): an ego vehicle driving, objects with class-typical sizes
and motion, occlusion by nearer objects, and a detector model with range-dependent noise and
misses, low-score false positives, persistent false positives on static structures and duplicate
detections of one object as two classes. docs/synthetic.md states the target statistics and
test/python/test_synthetic.py checks a generated set against them."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .sequence import Box, Detection, Frame, GroundTruth, Sequence

# Per class: share of objects, mean size (width, length, height) and its relative spread,
# typical speed (m/s) when moving, and the share that stands still.
CLASS_PROFILES = {
    "car":        dict(share=0.42, size=(1.95, 4.62, 1.73), speed=8.0, parked=0.35),
    "pedestrian": dict(share=0.25, size=(0.67, 0.73, 1.77), speed=1.3, parked=0.2),
    "truck":      dict(share=0.10, size=(2.51, 6.93, 2.84), speed=7.0, parked=0.4),
    "bicycle":    dict(share=0.06, size=(0.60, 1.70, 1.28), speed=4.0, parked=0.4),
    "motorcycle": dict(share=0.06, size=(0.77, 2.11, 1.47), speed=7.0, parked=0.4),
    "bus":        dict(share=0.06, size=(2.94, 11.19, 3.47), speed=6.0, parked=0.3),
    "trailer":    dict(share=0.05, size=(2.90, 12.29, 3.87), speed=6.0, parked=0.6),
}
SIZE_SPREAD = 0.08  # relative standard deviation of object sizes
CLASS_RANGE_M = 60.0  # objects live within this distance of the ego path


@dataclass
class DetectorModel:
    """How the simulated detector sees the world."""
    recall_near: float = 0.95          # detection probability at 0 m
    recall_drop_per_m: float = 0.007   # ... falling linearly with range
    occluded_recall_factor: float = 0.3
    position_noise_near: float = 0.08  # m, standard deviation at 0 m
    position_noise_per_m: float = 0.004
    size_noise: float = 0.05           # relative
    yaw_noise: float = 0.05            # rad
    heading_flip_rate: float = 0.03    # detections reported facing backwards
    velocity_noise: float = 0.3        # m/s
    false_positives_per_frame: float = 4.0
    persistent_false_positives: int = 2   # static structures seen as objects
    persistent_detection_rate: float = 0.7
    duplicate_rate: float = 0.05       # a truck or bus also reported as the other class
    # Score calibration: N(score_near - score_drop_per_m * range, score_spread), clipped to
    # [0.05, score_max]; false positives U(fp_score_low, fp_score_high), structures U(0.3, 0.5)
    # scaled by structure_score_scale.
    score_near: float = 0.85
    score_drop_per_m: float = 0.006
    score_spread: float = 0.1
    score_max: float = 1.0
    fp_score_low: float = 0.05
    fp_score_high: float = 0.4
    structure_score_scale: float = 1.0
    has_velocity: bool = True          # False: the detector reports no velocities


# Detector profiles that no training or choice ever sees (docs/synthetic.md "Held-out detector
# profiles"): each lies outside the training range on at least one axis.
HELD_OUT_PROFILES = {
    "low_confidence": DetectorModel(score_near=0.45, score_drop_per_m=0.004, score_spread=0.08, score_max=0.6,
                                    fp_score_low=0.05, fp_score_high=0.3, structure_score_scale=0.7),
    "noisy_positions": DetectorModel(position_noise_near=0.3, position_noise_per_m=0.012, yaw_noise=0.15,
                                     size_noise=0.12),
    "cluttered": DetectorModel(false_positives_per_frame=16.0, persistent_false_positives=8, duplicate_rate=0.2,
                               fp_score_high=0.6),
    "short_sighted_no_velocity": DetectorModel(recall_near=0.8, recall_drop_per_m=0.012, has_velocity=False),
}


# Domain randomisation of the training set (docs/synthetic.md "Held-out detector profiles"):
# every training scene draws each of these detector axes uniformly from its range, and reports
# velocities with probability VELOCITY_SHARE. The default detector lies inside every range; each
# held-out profile outside at least one (tested).
TRAINING_RANGE = {
    "score_near": (0.6, 0.95), "score_drop_per_m": (0.0, 0.008), "score_spread": (0.05, 0.15),
    "score_max": (0.8, 1.0), "fp_score_high": (0.3, 0.5),
    "position_noise_near": (0.04, 0.15), "position_noise_per_m": (0.0, 0.006),
    "yaw_noise": (0.0, 0.1), "size_noise": (0.0, 0.08),
    "false_positives_per_frame": (0.0, 8.0), "persistent_false_positives": (0, 4), "duplicate_rate": (0.0, 0.1),
    "recall_near": (0.85, 0.98), "recall_drop_per_m": (0.003, 0.009),
}
VELOCITY_SHARE = 2.0 / 3.0


def randomised_detector(rng: np.random.Generator) -> DetectorModel:
    """One training scene's detector, drawn from TRAINING_RANGE."""
    axes = {}
    for axis, (low, high) in TRAINING_RANGE.items():
        axes[axis] = int(rng.integers(low, high + 1)) if isinstance(low, int) else float(rng.uniform(low, high))
    return DetectorModel(**axes, has_velocity=bool(rng.random() < VELOCITY_SHARE))


def outside_training_range(detector: DetectorModel) -> list[str]:
    """The axes on which a detector lies outside the training range (with velocities always allowed)."""
    return [axis for axis, (low, high) in TRAINING_RANGE.items() if not low <= getattr(detector, axis) <= high]


@dataclass
class SceneConfig:
    duration_s: float = 20.0
    rate_hz: float = 2.0
    objects: int = 40
    ego_speed: float = 8.0
    detector: DetectorModel = field(default_factory=DetectorModel)


@dataclass
class _Object:
    instance: str
    object_class: str
    size: tuple[float, float, float]
    position: np.ndarray
    yaw: float
    speed: float
    yaw_rate: float
    acceleration: float
    group_velocity: np.ndarray | None = None


def _spawn(rng: np.random.Generator, name: str, index: int, object_class: str, around: np.ndarray,
           group: _Object | None) -> _Object:
    profile = CLASS_PROFILES[object_class]
    size = tuple(float(s * (1 + rng.normal(0, SIZE_SPREAD))) for s in profile["size"])
    if group is not None:  # pedestrians walk in groups: same heading and speed, a metre apart
        return _Object(f"{name}-{index}", object_class, size, group.position + rng.normal(0, 1.0, 2),
                       group.yaw, group.speed, 0.0, 0.0)
    position = around + rng.uniform(-CLASS_RANGE_M, CLASS_RANGE_M, 2)
    moving = rng.random() >= profile["parked"]
    speed = float(max(0.0, rng.normal(profile["speed"], 0.3 * profile["speed"]))) if moving else 0.0
    turning = moving and object_class not in ("pedestrian",) and rng.random() < 0.3
    return _Object(f"{name}-{index}", object_class, size, position, float(rng.uniform(-math.pi, math.pi)),
                   speed, float(rng.normal(0, 0.15)) if turning else 0.0,
                   float(rng.normal(0, 0.5)) if moving else 0.0)


def _occluded(target: np.ndarray, target_radius: float, blockers: list[tuple[np.ndarray, float]],
              ego: np.ndarray) -> bool:
    """Whether a nearer object covers the bearing of the target as seen from the ego."""
    offset = target - ego
    distance = float(np.linalg.norm(offset))
    if distance < 1e-6:
        return False
    bearing = math.atan2(offset[1], offset[0])
    half_width = math.atan2(target_radius, distance)
    for position, radius in blockers:
        o = position - ego
        d = float(np.linalg.norm(o))
        if d >= distance - 1.0 or d < 1e-6:
            continue
        gap = abs((math.atan2(o[1], o[0]) - bearing + math.pi) % (2 * math.pi) - math.pi)
        if gap < math.atan2(radius, d) - half_width * 0.5:
            return True
    return False


def generate_scene(name: str, seed: int, config: SceneConfig = SceneConfig()) -> Sequence:
    rng = np.random.default_rng(seed)
    detector = config.detector
    period = 1.0 / config.rate_hz
    frames = int(round(config.duration_s * config.rate_hz))
    ego_yaw_rate = float(rng.normal(0, 0.03))

    names = list(CLASS_PROFILES)
    shares = np.array([CLASS_PROFILES[c]["share"] for c in names])
    objects: list[_Object] = []
    while len(objects) < config.objects:
        object_class = str(rng.choice(names, p=shares / shares.sum()))
        group = objects[-1] if (object_class == "pedestrian" and objects and objects[-1].object_class
                                == "pedestrian" and rng.random() < 0.5) else None
        objects.append(_spawn(rng, name, len(objects), object_class,
                              np.array([config.ego_speed * config.duration_s / 2, 0.0]), group))
    structures = [np.array([rng.uniform(0, config.ego_speed * config.duration_s), rng.uniform(-15, 15)])
                  for _ in range(detector.persistent_false_positives)]

    sequence = Sequence(scene=name, detector="synthetic", detector_has_velocity=detector.has_velocity)
    ego, ego_yaw = np.zeros(2), 0.0
    for k in range(frames):
        t = k * period
        frame = Frame(sample_token=f"{name}-{k:06d}", timestamp=t,
                      ego_translation=(float(ego[0]), float(ego[1]), 0.0),
                      ego_rotation=(math.cos(ego_yaw / 2), 0.0, 0.0, math.sin(ego_yaw / 2)))
        visible = sorted(objects, key=lambda o: float(np.linalg.norm(o.position - ego)))
        blockers: list[tuple[np.ndarray, float]] = []
        for obj in visible:
            velocity = obj.speed * np.array([math.cos(obj.yaw), math.sin(obj.yaw)])
            box = Box((float(obj.position[0]), float(obj.position[1]), obj.size[2] / 2), obj.size, obj.yaw)
            frame.ground_truth.append(GroundTruth(obj.instance, box, obj.object_class,
                                                  (float(velocity[0]), float(velocity[1]))))
            distance = float(np.linalg.norm(obj.position - ego))
            radius = 0.5 * math.hypot(obj.size[0], obj.size[1])
            recall = max(0.0, detector.recall_near - detector.recall_drop_per_m * distance)
            if _occluded(obj.position, radius, blockers, ego):
                recall *= detector.occluded_recall_factor
            blockers.append((obj.position, radius))
            if rng.random() >= recall:
                continue
            sigma = detector.position_noise_near + detector.position_noise_per_m * distance
            position = obj.position + rng.normal(0, sigma, 2)
            yaw = obj.yaw + rng.normal(0, detector.yaw_noise)
            if rng.random() < detector.heading_flip_rate:
                yaw += math.pi
            yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
            size = tuple(float(s * (1 + rng.normal(0, detector.size_noise))) for s in obj.size)
            score = float(np.clip(rng.normal(detector.score_near - detector.score_drop_per_m * distance,
                                             detector.score_spread), 0.05, detector.score_max))
            measured_velocity = velocity + rng.normal(0, detector.velocity_noise, 2)
            reported = (float(measured_velocity[0]), float(measured_velocity[1])) if detector.has_velocity else None
            detection = Detection(Box((float(position[0]), float(position[1]), size[2] / 2), size, float(yaw)),
                                  obj.object_class, score, reported, obj.instance)
            frame.detections.append(detection)
            twin = {"truck": "bus", "bus": "truck", "trailer": "truck"}.get(obj.object_class)
            if twin and rng.random() < detector.duplicate_rate:  # the paper's failure case (iii)
                frame.detections.append(Detection(detection.box, twin, score * 0.6, detection.velocity, None))
        for _ in range(rng.poisson(detector.false_positives_per_frame)):
            object_class = str(rng.choice(names, p=shares / shares.sum()))
            size = CLASS_PROFILES[object_class]["size"]
            position = ego + rng.uniform(-CLASS_RANGE_M, CLASS_RANGE_M, 2)
            frame.detections.append(Detection(
                Box((float(position[0]), float(position[1]), size[2] / 2), size, float(rng.uniform(-3, 3))),
                object_class, float(rng.uniform(detector.fp_score_low, detector.fp_score_high)),
                _reported(tuple(rng.normal(0, 1.0, 2).tolist()), detector), None))
        for structure in structures:  # the paper's failure case (ii): static structures
            if rng.random() < detector.persistent_detection_rate:
                size = CLASS_PROFILES["car"]["size"]
                frame.detections.append(Detection(
                    Box((float(structure[0]), float(structure[1]), size[2] / 2), size, 0.0), "car",
                    float(rng.uniform(0.3, 0.5)) * detector.structure_score_scale,
                    _reported((0.0, 0.0), detector), None))
        sequence.frames.append(frame)

        # Advance the world by one period.
        for obj in objects:
            obj.speed = max(0.0, obj.speed + obj.acceleration * period)
            obj.yaw += obj.yaw_rate * period
            obj.position = obj.position + obj.speed * period * np.array([math.cos(obj.yaw), math.sin(obj.yaw)])
        ego_yaw += ego_yaw_rate * period
        ego = ego + config.ego_speed * period * np.array([math.cos(ego_yaw), math.sin(ego_yaw)])
    return _rounded(sequence)


def _reported(velocity: tuple, detector: DetectorModel) -> tuple | None:
    return velocity if detector.has_velocity else None


def _round_box(box: Box) -> Box:
    return Box(tuple(round(v, 3) for v in box.translation), tuple(round(v, 3) for v in box.size),
               round(box.yaw, 4))


def _round_pair(values: tuple[float, float] | None) -> tuple[float, float] | None:
    return None if values is None else (round(values[0], 3), round(values[1], 3))


def _rounded(sequence: Sequence) -> Sequence:
    """Millimetres and 1e-4 rad are finer than any detector: rounding keeps files small."""
    for frame in sequence.frames:
        frame.ego_translation = tuple(round(v, 3) for v in frame.ego_translation)
        frame.ego_rotation = tuple(round(v, 6) for v in frame.ego_rotation)
        for d in frame.detections:
            d.box, d.velocity, d.score = _round_box(d.box), _round_pair(d.velocity), round(d.score, 4)
        for g in frame.ground_truth:
            g.box, g.velocity = _round_box(g.box), _round_pair(g.velocity)
    return sequence
