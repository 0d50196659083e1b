"""What every baseline shares: its output record, box geometry (3D IoU / GIoU of upright boxes,
MCTrack's RO-GDIoU, BEV NMS) and the 10-state constant-velocity box Kalman filter of AB3DMOT and SimpleTrack."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from ..sequence import Box, Detection


@dataclass
class TrackOutput:
    track_id: int
    box: Box
    velocity: tuple[float, float]
    object_class: str
    score: float


def wrap_angle(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def bev_polygon(box: Box) -> shapely.Polygon:
    x, y, _ = box.translation
    w, l, _ = box.size
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    corners = [(x + c * dx - s * dy, y + s * dx + c * dy)
               for dx, dy in ((l / 2, w / 2), (-l / 2, w / 2), (-l / 2, -w / 2), (l / 2, -w / 2))]
    return shapely.Polygon(corners)


def _vertical_extent(box: Box) -> tuple[float, float]:
    z, h = box.translation[2], box.size[2]
    return z - h / 2.0, z + h / 2.0


def iou_3d(a: Box, b: Box) -> float:
    """Volume IoU of two upright boxes."""
    pa, pb = bev_polygon(a), bev_polygon(b)
    (a0, a1), (b0, b1) = _vertical_extent(a), _vertical_extent(b)
    overlap_h = max(0.0, min(a1, b1) - max(a0, b0))
    inter = pa.intersection(pb).area * overlap_h
    union = pa.area * (a1 - a0) + pb.area * (b1 - b0) - inter
    return inter / union if union > 0 else 0.0


def giou_3d(a: Box, b: Box) -> float:
    """Generalised 3D IoU (Rezatofighi et al.) as SimpleTrack computes it: IoU minus the share
    of the enclosing volume (BEV convex hull x joint height range) not covered by the union."""
    pa, pb = bev_polygon(a), bev_polygon(b)
    (a0, a1), (b0, b1) = _vertical_extent(a), _vertical_extent(b)
    overlap_h = max(0.0, min(a1, b1) - max(a0, b0))
    inter = pa.intersection(pb).area * overlap_h
    union = pa.area * (a1 - a0) + pb.area * (b1 - b0) - inter
    hull = shapely.convex_hull(shapely.union(pa, pb)).area * (max(a1, b1) - min(a0, b0))
    if union <= 0 or hull <= 0:
        return -1.0
    return inter / union - (hull - union) / hull


def ro_gdiou_bev(a: Box, b: Box, w1: float, w2: float) -> float:
    """MCTrack's rotated generalised distance IoU in the bird's-eye view: the BEV IoU minus w1 times
    the share of the smallest rotated rectangle around both boxes that their union leaves empty,
    minus w2 times the squared centre distance over that rectangle's squared diagonal. Range
    [-2, 1] when w1 + w2 = 2 (MCTrack's convention); 1 only for identical boxes."""
    pa, pb = bev_polygon(a), bev_polygon(b)
    inter = pa.intersection(pb).area
    union = pa.area + pb.area - inter
    enclosing = shapely.minimum_rotated_rectangle(shapely.union(pa, pb))
    corners = np.array(enclosing.exterior.coords[:3])
    side_a, side_b = np.linalg.norm(corners[1] - corners[0]), np.linalg.norm(corners[2] - corners[1])
    enclosing_area, diagonal_sq = side_a * side_b, side_a ** 2 + side_b ** 2
    if union <= 0 or enclosing_area <= 0:
        return -2.0
    centre_sq = (a.translation[0] - b.translation[0]) ** 2 + (a.translation[1] - b.translation[1]) ** 2
    return inter / union - w1 * (enclosing_area - union) / enclosing_area - w2 * centre_sq / diagonal_sq


def bev_nms(detections: list[Detection], iou_threshold: float) -> list[Detection]:
    """Per-class non-maximum suppression on bird's-eye IoU, highest score first."""
    kept: list[Detection] = []
    for detection in sorted(detections, key=lambda d: -d.score):
        polygon = bev_polygon(detection.box)
        suppressed = False
        for other in kept:
            if other.object_class != detection.object_class:
                continue
            other_polygon = bev_polygon(other.box)
            inter = polygon.intersection(other_polygon).area
            union = polygon.area + other_polygon.area - inter
            if union > 0 and inter / union > iou_threshold:
                suppressed = True
                break
        if not suppressed:
            kept.append(detection)
    return kept


@dataclass
class FilterTrack:
    """A track of the Kalman-filter baselines (AB3DMOT, SimpleTrack)."""
    track_id: int
    object_class: str
    kf: "BoxKalmanFilter"
    score: float
    hits: int = 1
    time_since_update: int = 0


def box_filter_noise(velocity_process_scale: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P0, Q, R) of AB3DMOT and SimpleTrack: P0 = 10 I with velocity variances x1000, Q = I with
    velocity variances x velocity_process_scale, R = I."""
    initial = np.eye(10)
    initial[7:, 7:] *= 1000.0
    initial *= 10.0
    process = np.eye(10)
    process[7:, 7:] *= velocity_process_scale
    return initial, process, np.eye(7)


class BoxKalmanFilter:
    """State [x, y, z, yaw, l, w, h, vx, vy, vz], measurement the 7 box values, constant velocity
    over `dt`. Orientation correction as in AB3DMOT: a measured heading more than 90 degrees
    from the state's is treated as the same box seen backwards."""

    def __init__(self, box: Box, initial: np.ndarray, process: np.ndarray,
                 measurement: np.ndarray) -> None:
        self.x = np.zeros(10)
        self.x[:7] = self._measurement(box)
        self.P = initial.copy()
        self.Q = process
        self.R = measurement
        self.H = np.eye(7, 10)

    @staticmethod
    def _measurement(box: Box) -> np.ndarray:
        w, l, h = box.size
        return np.array([*box.translation, wrap_angle(box.yaw), l, w, h])

    def predict(self, dt: float) -> None:
        F = np.eye(10)
        F[0, 7] = F[1, 8] = F[2, 9] = dt
        self.x = F @ self.x
        self.x[3] = wrap_angle(self.x[3])
        self.P = F @ self.P @ F.T + self.Q

    def update(self, box: Box) -> None:
        z = self._measurement(box)
        difference = wrap_angle(z[3] - self.x[3])
        if abs(difference) > math.pi / 2.0:
            self.x[3] = wrap_angle(self.x[3] + math.pi)
        y = z - self.H @ self.x
        y[3] = wrap_angle(y[3])
        S = self.H @ self.P @ self.H.T + self.R
        K = self.P @ self.H.T @ np.linalg.inv(S)
        self.x = self.x + K @ y
        self.x[3] = wrap_angle(self.x[3])
        self.P = (np.eye(10) - K @ self.H) @ self.P

    def box(self) -> Box:
        x, y, z, yaw, l, w, h = self.x[:7]
        return Box((float(x), float(y), float(z)), (float(w), float(l), float(h)), float(yaw))

    def velocity(self, seconds_per_step: float = 1.0) -> tuple[float, float]:
        return float(self.x[7] / seconds_per_step), float(self.x[8] / seconds_per_step)
