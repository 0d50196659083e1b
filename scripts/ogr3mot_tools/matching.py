"""Labels detections with the ground-truth object they belong to (training labels, the oracle)."""
from __future__ import annotations

from typing import Protocol, Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from .sequence import Box, Detection

# Bird's-eye centre distance (m) beyond which a detection is not the object, per class.
MATCH_GATE_M = {"car": 2.0, "truck": 2.5, "bus": 3.0, "trailer": 3.0, "motorcycle": 1.5,
                "bicycle": 1.5, "pedestrian": 1.0}


class Truth(Protocol):
    instance: str
    object_class: str
    box: Box


def match_detections(detections: list[Detection], truth: Sequence[Truth]) -> None:
    """Sets gt_instance of each detection: Hungarian assignment on bird's-eye centre distance
    within each class, pairs beyond the class gate left unmatched."""
    for object_class, gate in MATCH_GATE_M.items():
        det_index = [i for i, d in enumerate(detections) if d.object_class == object_class]
        gt_index = [j for j, g in enumerate(truth) if g.object_class == object_class]
        if not det_index or not gt_index:
            continue
        det_xy = np.array([detections[i].box.translation[:2] for i in det_index])
        gt_xy = np.array([truth[j].box.translation[:2] for j in gt_index])
        cost = np.linalg.norm(det_xy[:, None, :] - gt_xy[None, :, :], axis=2)
        rows, cols = linear_sum_assignment(np.where(cost <= gate, cost, 1e6))
        for r, c in zip(rows, cols):
            if cost[r, c] <= gate:
                detections[det_index[r]].gt_instance = truth[gt_index[c]].instance
