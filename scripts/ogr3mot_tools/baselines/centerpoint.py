"""CenterPoint's tracker (Yin et al., CVPR 2021): greedy closest-centre matching. With detector
velocity each detection is moved back by velocity * dt and compared with the tracks' last
positions; without it (PointRCNN) the tracks move forward with the velocity of their last two
matches instead. Per-class distance gates are CenterPoint's NUSCENE_CLS_VELOCITY_ERROR (m at
2 Hz), scaled by dt / 0.5 s for other frame rates; a track survives max_age = 3 frames without a
match and is output only in frames where it was matched."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..sequence import Detection
from .common import TrackOutput

MAX_DISTANCE_AT_2HZ = {"car": 4.0, "truck": 4.0, "bus": 5.5, "trailer": 3.0, "pedestrian": 1.0,
                       "motorcycle": 13.0, "bicycle": 3.0}
MAX_AGE = 3
NUSCENES_KEYFRAME_PERIOD_S = 0.5


@dataclass
class _Track:
    track_id: int
    object_class: str
    detection: Detection
    position: np.ndarray
    velocity: np.ndarray
    age: int = 1


class CenterPointTracker:
    def __init__(self) -> None:
        self.tracks: list[_Track] = []
        self.next_id = 1
        self.last_timestamp: float | None = None

    def step(self, timestamp: float, detections: list[Detection]) -> list[TrackOutput]:
        dt = 0.0 if self.last_timestamp is None else timestamp - self.last_timestamp
        self.last_timestamp = timestamp
        scale = dt / NUSCENES_KEYFRAME_PERIOD_S if dt > 0 else 1.0
        order = sorted(range(len(detections)), key=lambda i: -detections[i].score)
        detections = [detections[i] for i in order]

        def compensated(d: Detection) -> np.ndarray:
            xy = np.array(d.box.translation[:2])
            return xy - np.array(d.velocity) * dt if d.velocity is not None else xy

        predicted = [t.position + (t.velocity * dt if t.detection.velocity is None else 0.0)
                     for t in self.tracks]
        taken = [False] * len(self.tracks)
        matched: list[tuple[int, int]] = []
        for i, detection in enumerate(detections):
            gate = MAX_DISTANCE_AT_2HZ[detection.object_class] * scale
            best, best_distance = -1, np.inf
            point = compensated(detection)
            for j, track in enumerate(self.tracks):
                if taken[j] or track.object_class != detection.object_class:
                    continue
                distance = float(np.linalg.norm(point - predicted[j]))
                if distance <= gate and distance < best_distance:
                    best, best_distance = j, distance
            if best >= 0:
                taken[best] = True
                matched.append((i, best))

        alive: list[_Track] = []
        outputs: list[TrackOutput] = []
        matched_dets = {i for i, _ in matched}
        for i, j in matched:
            track, detection = self.tracks[j], detections[i]
            position = np.array(detection.box.translation[:2])
            if detection.velocity is not None:
                track.velocity = np.array(detection.velocity)
            elif dt > 0:
                track.velocity = (position - track.position) / dt
            track.position, track.detection, track.age = position, detection, 1
            alive.append(track)
        for i, detection in enumerate(detections):
            if i in matched_dets:
                continue
            velocity = np.array(detection.velocity) if detection.velocity is not None else np.zeros(2)
            alive.append(_Track(self.next_id, detection.object_class, detection,
                                np.array(detection.box.translation[:2]), velocity))
            self.next_id += 1
        for track in alive:
            d = track.detection
            outputs.append(TrackOutput(track.track_id, d.box, (float(track.velocity[0]), float(track.velocity[1])),
                                       track.object_class, d.score))
        for j, track in enumerate(self.tracks):
            if not taken[j] and track.age < MAX_AGE:
                track.age += 1
                track.position = track.position + track.velocity * dt  # coast, not output
                alive.append(track)
        self.tracks = alive
        return outputs
