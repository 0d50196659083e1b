"""An MCTrack-style tracker (Wang et al., 2024, "MCTrack: A Unified 3D Multi-Object Tracking
Framework for Autonomous Driving"), written from the paper and the published configurations of
megvii-research/MCTrack (config/kitti.yaml and config/nuscenes.yaml, online mode): RO-GDIoU
association in the bird's-eye view with per-class thresholds and weights, and decoupled Kalman
filters for position (with detector velocity as a measurement where the detector gives it), size
and yaw. docs/baselines.md lists every value and where this differs from the original.

Two profiles, picked on the first frame with detections: detections with velocities get the
nuScenes configuration (2 Hz, per-class values, Hungarian matching), detections without them the
KITTI configuration (10 Hz, constant-acceleration position filter, greedy matching; published
for cars only, so the other classes take their nuScenes association values). Lifetimes given
in frames are converted to seconds at the configuration's frame rate."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..sequence import Box, Detection
from .common import TrackOutput, bev_nms, ro_gdiou_bev, wrap_angle


@dataclass(frozen=True)
class ClassSettings:
    input_score: float     # detections below are dropped
    nms_iou: float         # per-class BEV NMS of the detections
    cost_threshold: float  # a pair matches when 1 - RO-GDIoU <= this
    w1: float              # RO-GDIoU weight of the empty enclosing area
    w2: float              # RO-GDIoU weight of the centre distance
    cost_state: str        # "predict", "back_predict" or "fusion" (mean of the two)
    max_coast_s: float     # a track unmatched for longer is deleted


@dataclass(frozen=True)
class Noise:
    """Diagonals of a filter's initial covariance P0, process noise Q and measurement noise R."""
    initial: tuple[float, ...]
    process: tuple[float, ...]
    measurement: tuple[float, ...]


@dataclass(frozen=True)
class Profile:
    classes: dict[str, ClassSettings]
    position: dict[str, Noise]   # constant velocity [x y vx vy] or acceleration [x y vx vy ax ay]
    constant_acceleration: bool
    size: Noise                  # [l w dl dw]
    yaw: Noise                   # [yaw yaw_rate]; measured: box yaw (and velocity heading)
    hungarian: bool              # else greedy, highest detection score first


def _nuscenes_class(input_score, nms_iou, cost_threshold, w1, w2, cost_state, predict_frames):
    return ClassSettings(input_score, nms_iou, cost_threshold, w1, w2, cost_state, predict_frames * 0.5)


# config/nuscenes.yaml (FRAME_RATE 2): INPUT_SCORE, NMS_THRE, BEV COST_THRE, WEIGHT_RO_GDIOU,
# COST_STATE and PREDICT_BBOX_LENGTH per class.
_NUSCENES_CLASSES = {
    "car": _nuscenes_class(0.15, 0.04, 1.10, 0.5, 1.5, "back_predict", 17),
    "pedestrian": _nuscenes_class(0.16, 0.08, 2.06, 1.0, 1.0, "back_predict", 7),
    "bicycle": _nuscenes_class(0.20, 0.08, 2.00, 1.0, 1.0, "predict", 13),
    "motorcycle": _nuscenes_class(0.15, 0.06, 2.06, 1.0, 1.0, "fusion", 22),
    "bus": _nuscenes_class(0.16, 0.08, 1.60, 1.0, 1.0, "predict", 14),
    "trailer": _nuscenes_class(0.17, 0.12, 1.26, 1.0, 1.0, "back_predict", 7),
    "truck": _nuscenes_class(0.0, 0.05, 1.16, 1.0, 1.0, "back_predict", 22),
}
# KALMAN_FILTER_POSE CV NOISE per class, measurement [x y vx vy].
_NUSCENES_POSITION = {
    "car": Noise((1, 1, 10, 10), (0.5, 0.5, 1.5, 1.5), (0.7, 0.7, 0.5, 0.5)),
    "pedestrian": Noise((1, 1, 10, 10), (1.5, 1.5, 1.5, 1.5), (2.0, 2.0, 3.5, 3.5)),
    "bicycle": Noise((1, 1, 1, 1), (0.3, 0.3, 1.0, 1.0), (0.1, 0.1, 1.0, 1.0)),
    "motorcycle": Noise((1, 1, 10, 10), (0.5, 0.5, 4.0, 4.0), (0.1, 0.1, 0.1, 0.1)),
    "bus": Noise((100, 100, 100, 100), (0.5, 0.5, 1.5, 1.5), (1.5, 1.5, 500, 500)),
    "trailer": Noise((1, 1, 10, 10), (0.3, 0.3, 0.1, 0.1), (2.0, 2.0, 2.5, 2.5)),
    "truck": Noise((1, 1, 10, 10), (0.1, 0.1, 2.0, 2.0), (1.5, 1.5, 4.0, 4.0)),
}
_YAW = Noise((0.1, 0.1), (0.1, 0.1), (0.2, 5.0))

NUSCENES_PROFILE = Profile(
    classes=_NUSCENES_CLASSES, position=_NUSCENES_POSITION, constant_acceleration=False,
    size=Noise((1, 1, 10, 10), (0.5, 0.5, 1.5, 1.5), (2.0, 2.0)), yaw=_YAW, hungarian=True)

# config/kitti.yaml (FRAME_RATE 10, cars only): INPUT_SCORE online 0.435, NMS_THRE 0.08, COST_THRE
# 1.4 with w1 = w2 = 1, COST_STATE Predict, PREDICT_BBOX_LENGTH 16, the CA position filter.
_KITTI_CAR = ClassSettings(0.435, 0.08, 1.4, 1.0, 1.0, "predict", 16 * 0.1)
_KITTI_POSITION = Noise((1, 1, 1, 1, 1, 1), (2.0, 2.0, 1.0, 0.5, 1.0, 1.5), (0.5, 0.5))
KITTI_PROFILE = Profile(
    classes={name: ClassSettings(_KITTI_CAR.input_score, s.nms_iou, s.cost_threshold, s.w1, s.w2,
                                 "predict", _KITTI_CAR.max_coast_s)
             for name, s in _NUSCENES_CLASSES.items()} | {"car": _KITTI_CAR},
    position={name: _KITTI_POSITION for name in _NUSCENES_CLASSES}, constant_acceleration=True,
    size=Noise((1, 1, 10, 10), (0.5, 0.5, 5, 5), (0.02, 0.02)), yaw=_YAW, hungarian=False)


class _KalmanFilter:
    """Linear Kalman filter with diagonal noise; `wrapped` names the measurement rows that are
    angles (their residual is wrapped to [-pi, pi))."""

    def __init__(self, state: np.ndarray, noise: Noise) -> None:
        self.x = state.astype(float)
        self.P = np.diag(noise.initial).astype(float)
        self.Q = np.diag(noise.process).astype(float)
        self.R_full = np.array(noise.measurement, dtype=float)

    def predict(self, F: np.ndarray) -> None:
        self.x = F @ self.x
        self.P = F @ self.P @ F.T + self.Q

    def update(self, z: np.ndarray, H: np.ndarray, rows: list[int], wrapped: tuple[int, ...] = ()) -> None:
        y = z - H @ self.x
        for row in wrapped:
            y[row] = wrap_angle(y[row])
        S = H @ self.P @ H.T + np.diag(self.R_full[rows])
        K = self.P @ H.T @ np.linalg.inv(S)
        self.x = self.x + K @ y
        self.P = (np.eye(len(self.x)) - K @ H) @ self.P


def _motion_matrix(dt: float, order: int) -> np.ndarray:
    """Transition of [p (2), v (2)] or [p, v, a] over dt, per axis."""
    blocks = [[1.0, dt, 0.5 * dt * dt], [0.0, 1.0, dt], [0.0, 0.0, 1.0]]
    F = np.zeros((2 * order, 2 * order))
    for i in range(order):
        for j in range(order):
            F[2 * i:2 * i + 2, 2 * j:2 * j + 2] = np.eye(2) * blocks[i][j]
    return F


class _Track:
    def __init__(self, track_id: int, detection: Detection, profile: Profile, timestamp: float) -> None:
        self.track_id = track_id
        self.object_class = detection.object_class
        self.settings = profile.classes[detection.object_class]
        self.order = 3 if profile.constant_acceleration else 2
        # The constant-velocity filter measures the detector's velocity (the nuScenes profile).
        self.measures_velocity = not profile.constant_acceleration
        velocity = (detection.velocity if self.measures_velocity else None) or (0.0, 0.0)
        x, y, _ = detection.box.translation
        w, l, _ = detection.box.size
        self.position = _KalmanFilter(np.array([x, y, *velocity, 0, 0][:2 * self.order]),
                                      profile.position[detection.object_class])
        self.size = _KalmanFilter(np.array([l, w, 0.0, 0.0]), profile.size)
        self.yaw = _KalmanFilter(np.array([detection.box.yaw, 0.0]), profile.yaw)
        self.last = detection
        self.last_box = self.predicted = detection.box
        self.last_matched = timestamp
        self.score = detection.score

    def predict(self, dt: float) -> None:
        self.position.predict(_motion_matrix(dt, self.order))
        self.size.predict(_motion_matrix(dt, 2))  # [l w dl dw] moves like [x y vx vy]
        self.yaw.predict(np.array([[1.0, dt], [0.0, 1.0]]))
        self.predicted = self.box()

    def box(self) -> Box:
        """The filters' current box (height and z from the last detection)."""
        (x, y), (l, w) = self.position.x[:2], self.size.x[:2]
        return Box((float(x), float(y), self.last.box.translation[2]), (float(w), float(l), self.last.box.size[2]),
                   float(wrap_angle(self.yaw.x[0])))

    def update(self, detection: Detection, timestamp: float) -> None:
        x, y, _ = detection.box.translation
        w, l, _ = detection.box.size
        n = 2 * self.order
        if self.measures_velocity and detection.velocity is not None:
            self.position.update(np.array([x, y, *detection.velocity]), np.eye(4, n), [0, 1, 2, 3])
        else:
            self.position.update(np.array([x, y]), np.eye(2, n), [0, 1])
        self.size.update(np.array([l, w]), np.eye(2, 4), [0, 1])
        yaw = detection.box.yaw
        if abs(wrap_angle(yaw - self.yaw.x[0])) > math.pi / 2.0:  # the same box seen backwards
            yaw = wrap_angle(yaw + math.pi)
        if detection.velocity is not None and math.hypot(*detection.velocity) > 0.0:
            heading = math.atan2(detection.velocity[1], detection.velocity[0])
            self.yaw.update(np.array([yaw, heading]), np.array([[1.0, 0.0], [1.0, 0.0]]), [0, 1], (0, 1))
        else:
            self.yaw.update(np.array([yaw]), np.array([[1.0, 0.0]]), [0], (0,))
        self.last = detection
        self.last_box = self.predicted = self.box()
        self.last_matched = timestamp
        self.score = detection.score


# 1 - RO-GDIoU is at most 1 + w1 + w2 = 3.
_MAX_COST = 3.0
# Pairs whose centres are more than this many times the sum of the boxes' BEV half-diagonals apart
# are not evaluated (a shortcut, like SimpleTrack's 30 m): over random sizes and headings their
# cost was never below 2.28, above every class's threshold (at most 2.06).
_GATE_RADII = 4.0


def _beyond_gate(a: Box, b: Box) -> bool:
    reach = _GATE_RADII * 0.5 * (math.hypot(a.size[0], a.size[1]) + math.hypot(b.size[0], b.size[1]))
    return math.hypot(a.translation[0] - b.translation[0], a.translation[1] - b.translation[1]) > reach


class MCTrackTracker:
    def __init__(self) -> None:
        self.tracks: list[_Track] = []
        self.next_id = 1
        self.last_timestamp: float | None = None
        self.profile: Profile | None = None

    def _cost(self, track: _Track, detection: Detection, dt: float) -> float:
        """1 - RO-GDIoU of the class's cost state: the track's prediction against the detection,
        the track's last box against the detection moved back by its velocity, or their mean."""
        s = track.settings
        vx, vy = detection.velocity or (0.0, 0.0)
        x, y, z = detection.box.translation
        moved_back = Box((x - vx * dt, y - vy * dt, z), detection.box.size, detection.box.yaw)
        pairs = {"predict": [(track.predicted, detection.box)], "back_predict": [(track.last_box, moved_back)],
                 "fusion": [(track.predicted, detection.box), (track.last_box, moved_back)]}[s.cost_state]
        if all(_beyond_gate(a, b) for a, b in pairs):
            return _MAX_COST
        return float(np.mean([1.0 - ro_gdiou_bev(a, b, s.w1, s.w2) for a, b in pairs]))

    def _match(self, detections: list[Detection], tracks: list[_Track], dt: float) -> list[tuple[int, int]]:
        if not detections or not tracks:
            return []
        threshold = tracks[0].settings.cost_threshold
        costs = np.array([[self._cost(t, d, dt) for t in tracks] for d in detections])
        if self.profile.hungarian:
            rows, cols = linear_sum_assignment(np.where(costs <= threshold, costs, 1e6))
            return [(r, c) for r, c in zip(rows, cols) if costs[r, c] <= threshold]
        pairs, taken = [], set()
        for r in sorted(range(len(detections)), key=lambda i: -detections[i].score):
            free = [c for c in range(len(tracks)) if c not in taken]
            if free:
                c = min(free, key=lambda c: costs[r, c])
                if costs[r, c] <= threshold:
                    pairs.append((r, c))
                    taken.add(c)
        return pairs

    def step(self, timestamp: float, detections: list[Detection]) -> list[TrackOutput]:
        dt = 0.0 if self.last_timestamp is None else timestamp - self.last_timestamp
        self.last_timestamp = timestamp
        if self.profile is None and detections:
            has_velocity = any(d.velocity is not None for d in detections)
            self.profile = NUSCENES_PROFILE if has_velocity else KITTI_PROFILE
        for track in self.tracks:
            track.predict(dt)
        matched: list[_Track] = []
        for object_class in sorted({d.object_class for d in detections}):
            settings = self.profile.classes[object_class]
            candidates = [d for d in detections if d.object_class == object_class and d.score >= settings.input_score]
            candidates = bev_nms(candidates, settings.nms_iou)
            tracks = [t for t in self.tracks if t.object_class == object_class]
            pairs = self._match(candidates, tracks, dt)
            for r, c in pairs:
                tracks[c].update(candidates[r], timestamp)
                matched.append(tracks[c])
            taken = {r for r, _ in pairs}
            for r, detection in enumerate(candidates):
                if r not in taken:
                    track = _Track(self.next_id, detection, self.profile, timestamp)
                    self.next_id += 1
                    self.tracks.append(track)
                    matched.append(track)
        self.tracks = [t for t in self.tracks if timestamp - t.last_matched <= t.settings.max_coast_s + 1e-9]
        return [TrackOutput(t.track_id, t.last_box, (float(t.position.x[2]), float(t.position.x[3])),
                            t.object_class, t.score) for t in matched]
