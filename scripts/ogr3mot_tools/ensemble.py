"""An ensemble of exported NMP models: one TorchScript model with the same inputs, attributes and
outputs as each member, whose scores are the mean of the members' probabilities. The C++
classifier loads it like any model (the weights digest covers every member); it costs one forward
pass per member."""
import json
from pathlib import Path
from typing import List, Sequence, Tuple

import torch
from torch import Tensor, nn

from .nmp import weights_digest

# What the C++ loader reads and checks: every member must agree on it.
SHARED_ATTRIBUTES = ("feature_schema_version", "window_frames", "iterations", "use_velocity", "velocity_optional",
                     "classes")


class NmpEnsemble(nn.Module):
    feature_schema_version: int
    window_frames: int
    iterations: int
    use_velocity: bool
    velocity_optional: bool
    classes: List[str]
    training_info: str
    weights_sha256: str

    def __init__(self, members: Sequence[nn.Module]) -> None:
        super().__init__()
        if not members:
            raise ValueError("an ensemble needs at least one member")
        for name in SHARED_ATTRIBUTES:
            # Models exported before velocity_optional existed lack it (one kind of detector).
            values = [getattr(m, name, False) for m in members]
            if any(v != values[0] for v in values):
                raise ValueError(f"the members differ in {name}: {values}")
            setattr(self, name, values[0])
        self.classes = list(self.classes)
        self.members = nn.ModuleList(members)
        self.training_info = "{}"
        self.weights_sha256 = ""

    def forward(self, detection: Tensor, track: Tensor, detection_edge: Tensor, track_edge: Tensor,
                edge_source: Tensor, edge_target: Tensor, track_edge_track: Tensor,
                track_edge_detection: Tensor) -> Tuple[Tensor, Tensor, Tensor]:
        nodes = detection.new_zeros(detection.size(0))
        edges = detection.new_zeros(edge_source.size(0))
        track_edges = detection.new_zeros(track_edge_track.size(0))
        for member in self.members:
            n, e, t = member(detection, track, detection_edge, track_edge, edge_source, edge_target,
                             track_edge_track, track_edge_detection)
            nodes, edges, track_edges = nodes + n, edges + e, track_edges + t
        count = float(len(self.members))
        return nodes / count, edges / count, track_edges / count


def write_ensemble(member_paths: Sequence[Path], out: Path) -> None:
    """Saves the ensemble of the exported models at member_paths to out. Its description (inside
    the model as training_info, and as the JSON sidecar) is the first member's (rate, config,
    settings, schema) without its training curve, plus each member's file name and training
    description."""
    members = [torch.jit.load(str(path), map_location="cpu").eval() for path in member_paths]
    ensemble = NmpEnsemble(members)
    # Members by file name: the folder they were made in means nothing where the ensemble is used.
    described = [{"file": Path(path).name, **json.loads(m.training_info)} for path, m in zip(member_paths, members)]
    description = json.loads(Path(member_paths[0]).with_suffix(".json").read_text())
    description.pop("history", None)
    description.pop("head_metrics", None)
    description["ensemble_of"] = described
    ensemble.training_info = json.dumps(description)
    ensemble.weights_sha256 = weights_digest(ensemble)
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.jit.script(ensemble).save(str(out))
    out.with_suffix(".json").write_text(json.dumps(description, indent=2))
