"""The track-edge shortcut of stage-one training, measured: when only real objects hold tracks
(the oracle drives the tracker), "a detection with a track edge is real" is nearly always true,
and a model learns to reject every detection without one, so new objects start late or never.
The statistics compare training graphs with the graphs the tracker really builds at inference."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Optional

import numpy as np

Graph = dict
Scorer = Callable[[Graph], np.ndarray]  # a graph -> its detection-node scores


@dataclass
class ShortcutStatistics:
    detections: int
    p_true_with_track_edge: float     # P(detection is real | it has a track edge)
    p_true_without_track_edge: float  # P(detection is real | it has none)
    trackless_true: int               # real detections without a track edge
    trackless_true_recall: float      # of those, the share a model scores at/above the threshold

    def row(self, name: str) -> str:
        return (f"| {name} | {self.detections} | {self.p_true_with_track_edge:.3f} | "
                f"{self.p_true_without_track_edge:.3f} | {self.trackless_true} | {self.trackless_true_recall:.3f} |")


TABLE_HEADER = ("| graphs | detections | P(true \\| track edge) | P(true \\| no track edge) | trackless true "
                "| trackless-true recall |\n|---|---|---|---|---|---|")


def _share(numerator: int, denominator: int) -> float:
    return numerator / denominator if denominator else float("nan")


def shortcut_statistics(graphs: Iterable[Graph], scorer: Optional[Scorer] = None,
                        threshold: float = 0.5) -> ShortcutStatistics:
    """Over every detection node of the graphs (all window frames). Without a scorer the recall
    is NaN."""
    with_edge = true_with_edge = without_edge = true_without_edge = recalled = 0
    for graph in graphs:
        real = np.asarray(graph["label_detection"]) >= 0.5
        has_edge = np.zeros(len(real), dtype=bool)
        has_edge[np.asarray(graph["track_edge_detection"], dtype=np.int64)] = True
        with_edge += int(has_edge.sum())
        true_with_edge += int((real & has_edge).sum())
        without_edge += int((~has_edge).sum())
        trackless_true = real & ~has_edge
        true_without_edge += int(trackless_true.sum())
        if scorer is not None and trackless_true.any():
            recalled += int((scorer(graph)[trackless_true] >= threshold).sum())
    return ShortcutStatistics(
        detections=with_edge + without_edge,
        p_true_with_track_edge=_share(true_with_edge, with_edge),
        p_true_without_track_edge=_share(true_without_edge, without_edge),
        trackless_true=true_without_edge,
        trackless_true_recall=_share(recalled, true_without_edge) if scorer is not None else float("nan"))
