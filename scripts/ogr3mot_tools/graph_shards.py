"""Graph shards: labelled training graphs from the C++ core saved as one compressed .npz file,
so that training runs where the core cannot be built (a GPU machine without PCL or ROS)."""
from pathlib import Path
from typing import Dict, List

import numpy as np

Graph = Dict[str, np.ndarray]


def save_shard(graphs: List[Graph], path: Path) -> None:
    """Each array of each graph under the key '<index>/<name>'."""
    arrays = {f"{i}/{name}": np.asarray(value) for i, g in enumerate(graphs) for name, value in g.items()}
    arrays["count"] = np.array(len(graphs))
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)


def load_shard(path: Path) -> List[Graph]:
    with np.load(path) as data:
        graphs: List[Graph] = [{} for _ in range(int(data["count"]))]
        for key in data.files:
            if key == "count":
                continue
            index, name = key.split("/", 1)
            graphs[int(index)][name] = data[key]
    return graphs
