"""Graph shards: labelled training graphs from the C++ core saved as one compressed .npz file,
so that training runs where the core cannot be built (a GPU machine without PCL or ROS).

Each field the network and its labels need is stored once, the graphs' rows concatenated, with
the row count of every graph beside it ('<field>' and '<field>.rows'): one array per field
instead of one per graph and field keeps the file small (zip headers dominated otherwise) and
loading fast. Index arrays are local to their graph and fit int32."""
from pathlib import Path
from typing import Dict, List

import numpy as np

from .nmp import MODEL_INPUTS

Graph = Dict[str, np.ndarray]

FEATURE_FIELDS, INDEX_FIELDS = MODEL_INPUTS[:4], MODEL_INPUTS[4:]
LABEL_FIELDS = ("label_detection", "label_detection_edge", "label_track_edge")
FIELDS = FEATURE_FIELDS + INDEX_FIELDS + LABEL_FIELDS


def _stored_type(name: str) -> type:
    return np.int32 if name in INDEX_FIELDS else np.float32


def save_shard(graphs: List[Graph], path: Path) -> None:
    arrays = {}
    for name in FIELDS:
        parts = [np.asarray(g[name], dtype=_stored_type(name)) for g in graphs]
        arrays[name] = np.concatenate(parts) if parts else np.zeros(0, _stored_type(name))
        arrays[name + ".rows"] = np.array([len(p) for p in parts], dtype=np.int64)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)


def load_shard(path: Path) -> List[Graph]:
    with np.load(path) as data:
        count = len(data[FIELDS[0] + ".rows"])
        graphs: List[Graph] = [{} for _ in range(count)]
        for name in FIELDS:
            values = data[name]
            if name in INDEX_FIELDS:
                values = values.astype(np.int64)
            bounds = np.concatenate([[0], np.cumsum(data[name + ".rows"])])
            for k in range(count):
                graphs[k][name] = values[bounds[k]:bounds[k + 1]]
    return graphs
