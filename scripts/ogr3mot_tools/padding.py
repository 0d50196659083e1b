"""Graphs padded to fixed size buckets, the shapes a CUDA graph is captured for (issue: CUDA graphs
with bucketed shapes). One padding node of each kind sits after the real ones; every padded edge
joins padding nodes only, so no real node reads a padded row and the real rows' scores stay those
of the unpadded graph (test/python/test_padding.py checks it on the shipped models)."""
from typing import List, Sequence, Tuple

from torch import Tensor

from .nmp import FEATURE_WIDTHS, MODEL_INPUTS

# Rows per input kind: detection nodes, track nodes, detection edges, track edges.
Buckets = Tuple[int, int, int, int]


def bucket_of(count: int, smallest: int = 16) -> int:
    """The smallest power of two (at least `smallest`) that holds count real rows and the padding row."""
    size = smallest
    while size < count + 1:
        size *= 2
    return size


def buckets_for(inputs: Sequence[Tensor]) -> Buckets:
    """One size for every kind, the bucket of the kind with the most rows (graph_padding.h)."""
    size = bucket_of(max(inputs[k].size(0) for k in range(4)))
    return size, size, size, size


def padded(inputs: Sequence[Tensor], buckets: Buckets) -> List[Tensor]:
    """The eight model inputs (MODEL_INPUTS order) grown to the buckets: zero feature rows, and
    index rows that point at the padding detection (row n_D) and padding track node (row n_T)."""
    detections, tracks, detection_edges, track_edges = buckets
    rows = dict(zip(MODEL_INPUTS, (detections, tracks, detection_edges, track_edges,
                                   detection_edges, detection_edges, track_edges, track_edges)))
    pad_detection, pad_track = inputs[0].size(0), inputs[1].size(0)
    if pad_detection >= detections or pad_track >= tracks or inputs[2].size(0) >= detection_edges \
            or inputs[3].size(0) >= track_edges:
        raise ValueError(f"graph of sizes {[x.size(0) for x in inputs[:4]]} does not fit buckets {buckets}")
    fill = {"detection_edge_source": pad_detection, "detection_edge_target": pad_detection,
            "track_edge_track_node": pad_track, "track_edge_detection": pad_detection}
    out = []
    for name, tensor in zip(MODEL_INPUTS, inputs):
        if name in FEATURE_WIDTHS:
            grown = tensor.new_zeros(rows[name], FEATURE_WIDTHS[name])
        else:
            grown = tensor.new_full((rows[name],), fill[name])
        grown[:tensor.size(0)] = tensor
        out.append(grown)
    return out


def real_rows(scores: Sequence[Tensor], inputs: Sequence[Tensor]) -> List[Tensor]:
    """The scores of the real detections, detection edges and track edges of a padded forward."""
    counts = (inputs[0].size(0), inputs[2].size(0), inputs[3].size(0))
    return [s[:n] for s, n in zip(scores, counts)]
