"""AB3DMOT (Weng et al., IROS 2020): per class, 3D IoU between detections and Kalman-predicted
tracks, Hungarian matching, matches below iou_threshold rejected; a constant-velocity Kalman
filter per track stepping once per frame. Values of the 2020 release: max_age 2, min_hits 3,
IoU threshold 0.01, P0 = 10 I with velocity variances x1000, Q = I with velocity x0.01, R = I."""
from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..sequence import Detection
from .common import BoxKalmanFilter, FilterTrack, TrackOutput, box_filter_noise, iou_3d


class Ab3dmotTracker:
    def __init__(self, max_age: int = 2, min_hits: int = 3, iou_threshold: float = 0.01) -> None:
        self.max_age, self.min_hits, self.iou_threshold = max_age, min_hits, iou_threshold
        self.tracks: list[FilterTrack] = []
        self.frame_count = 0
        self.next_id = 1
        self.last_timestamp: float | None = None
        self.frame_period = 1.0

    def step(self, timestamp: float, detections: list[Detection]) -> list[TrackOutput]:
        if self.last_timestamp is not None and timestamp > self.last_timestamp:
            self.frame_period = timestamp - self.last_timestamp  # only to report m/s
        self.last_timestamp = timestamp
        self.frame_count += 1
        for track in self.tracks:
            track.kf.predict(1.0)  # AB3DMOT's filter steps in frames, not seconds
            track.time_since_update += 1

        matched_tracks: set[int] = set()
        for object_class in sorted({d.object_class for d in detections} | {t.object_class for t in self.tracks}):
            det_index = [i for i, d in enumerate(detections) if d.object_class == object_class]
            trk_index = [j for j, t in enumerate(self.tracks) if t.object_class == object_class]
            matched_dets: set[int] = set()
            if det_index and trk_index:
                predicted = [self.tracks[j].kf.box() for j in trk_index]
                iou = np.array([[iou_3d(detections[i].box, p) for p in predicted] for i in det_index])
                rows, cols = linear_sum_assignment(-iou)
                for r, c in zip(rows, cols):
                    if iou[r, c] < self.iou_threshold:
                        continue
                    track = self.tracks[trk_index[c]]
                    track.kf.update(detections[det_index[r]].box)
                    track.score = detections[det_index[r]].score
                    track.hits += 1
                    track.time_since_update = 0
                    matched_dets.add(det_index[r])
                    matched_tracks.add(trk_index[c])
            for i in det_index:
                if i in matched_dets:
                    continue
                initial, process, measurement = box_filter_noise(velocity_process_scale=0.01)
                self.tracks.append(FilterTrack(self.next_id, object_class,
                                          BoxKalmanFilter(detections[i].box, initial, process, measurement),
                                          detections[i].score))
                self.next_id += 1

        outputs = [TrackOutput(t.track_id, t.kf.box(), t.kf.velocity(self.frame_period), t.object_class,
                               t.score)
                   for t in self.tracks
                   if t.time_since_update < self.max_age
                   and (t.hits >= self.min_hits or self.frame_count <= self.min_hits)]
        self.tracks = [t for t in self.tracks if t.time_since_update < self.max_age]
        return outputs
