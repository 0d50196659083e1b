"""SimpleTrack (Pang et al., 2021) with its published nuScenes GIoU configuration,
configs/nu_configs/giou.yaml of tusen-ai/SimpleTrack (commit 115d89f), value by value:
  running.score_threshold 0.01, max_age_since_update 2, min_hits_to_birth 0,
  match_type bipartite (Hungarian), asso giou, asso_thres.giou 1.5 (distance 1 - GIoU),
  motion_model kf (no detector velocity), covariance default, redundancy.mode default,
  data_loader.nms true with nms_thres 0.1.
Per class (SimpleTrack runs one tracker per class). The 'kf' motion model is the 10-state box
filter with filterpy's defaults Q = I and R = I and P0 = 10 I with velocity variances x1000,
stepping over the time lag in seconds. A track not associated keeps its prediction with its
score multiplied by 0.01 per step and is output like that (SimpleTrack's result creation
writes every live track)."""
from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..sequence import Detection
from .common import BoxKalmanFilter, FilterTrack, TrackOutput, bev_nms, box_filter_noise, giou_3d

SCORE_THRESHOLD = 0.01
MAX_AGE_SINCE_UPDATE = 2
GIOU_DISTANCE_THRESHOLD = 1.5
NMS_IOU_THRESHOLD = 0.1
UNMATCHED_SCORE_DECAY = 0.01
# Pairs farther apart than this (m) are never matched: a shortcut, as their GIoU is far below -0.5.
MAX_PAIR_DISTANCE_M = 30.0


class SimpleTrackTracker:
    def __init__(self) -> None:
        self.tracks: list[FilterTrack] = []
        self.next_id = 1
        self.last_timestamp: float | None = None

    def _distance(self, detection: Detection, track: FilterTrack) -> float:
        box = track.kf.box()
        dx = detection.box.translation[0] - box.translation[0]
        dy = detection.box.translation[1] - box.translation[1]
        if dx * dx + dy * dy > MAX_PAIR_DISTANCE_M ** 2:
            return 2.0
        return 1.0 - giou_3d(detection.box, box)

    def step(self, timestamp: float, detections: list[Detection]) -> list[TrackOutput]:
        dt = 0.0 if self.last_timestamp is None else timestamp - self.last_timestamp
        self.last_timestamp = timestamp
        detections = bev_nms([d for d in detections if d.score >= SCORE_THRESHOLD], NMS_IOU_THRESHOLD)
        for track in self.tracks:
            track.kf.predict(dt)
            track.time_since_update += 1
            track.score *= UNMATCHED_SCORE_DECAY

        for object_class in sorted({d.object_class for d in detections} | {t.object_class for t in self.tracks}):
            det_index = [i for i, d in enumerate(detections) if d.object_class == object_class]
            trk_index = [j for j, t in enumerate(self.tracks) if t.object_class == object_class]
            matched_dets: set[int] = set()
            if det_index and trk_index:
                distance = np.array([[self._distance(detections[i], self.tracks[j]) for j in trk_index]
                                     for i in det_index])
                rows, cols = linear_sum_assignment(distance)
                for r, c in zip(rows, cols):
                    if distance[r, c] > GIOU_DISTANCE_THRESHOLD:
                        continue
                    track = self.tracks[trk_index[c]]
                    track.kf.update(detections[det_index[r]].box)
                    track.score = detections[det_index[r]].score
                    track.time_since_update = 0
                    matched_dets.add(det_index[r])
            for i in det_index:
                if i not in matched_dets:
                    initial, process, measurement = box_filter_noise(velocity_process_scale=1.0)
                    self.tracks.append(FilterTrack(self.next_id, object_class,
                                              BoxKalmanFilter(detections[i].box, initial, process, measurement),
                                              detections[i].score))
                    self.next_id += 1

        self.tracks = [t for t in self.tracks if t.time_since_update < MAX_AGE_SINCE_UPDATE]
        return [TrackOutput(t.track_id, t.kf.box(), t.kf.velocity(), t.object_class, t.score)
                for t in self.tracks]
