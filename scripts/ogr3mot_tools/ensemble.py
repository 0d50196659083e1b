"""An ensemble of exported NMP models: one TorchScript model with the same inputs, attributes and
outputs as each member, whose scores are the mean of the members' probabilities. The members'
weights are stacked, so each layer of all members is one batched matrix product: one pass over
the network for the whole ensemble instead of one per member. The C++ classifier loads it like
any model (the weights digest covers every member)."""
import json
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import torch
from torch import Tensor, nn

from .nmp import LinearRelu, NmpNetwork, Normaliser, model_arguments, weights_digest

# What the C++ loader reads and checks: every member must agree on it.
SHARED_ATTRIBUTES = ("feature_schema_version", "window_frames", "iterations", "use_velocity", "velocity_optional",
                     "classes")


class StackedLinear(nn.Module):
    """The same linear layer of K members (with its ReLU, if it has one) on K stacks of rows:
    (K, rows, in) -> (K, rows, out) in one batched matrix product."""

    relu: bool

    def __init__(self, layers: Sequence[nn.Linear], relu: bool) -> None:
        super().__init__()
        self.relu = relu
        self.weight = nn.Parameter(torch.stack([layer.weight.detach().t() for layer in layers]))
        self.bias = nn.Parameter(torch.stack([layer.bias.detach() for layer in layers]).unsqueeze(1))

    def forward(self, x: Tensor) -> Tensor:
        y = torch.baddbmm(self.bias, x, self.weight)
        return torch.relu(y) if self.relu else y


class NmpEnsemble(NmpNetwork):
    """The members' network with every linear layer stacked (StackedLinear) and every input
    normaliser holding one row of statistics per member, so the first layer's inputs fan out to
    (members, rows, features) and the rest of the network runs unchanged on them."""

    member_count: int

    def __init__(self, members: Sequence[nn.Module]) -> None:
        if not members:
            raise ValueError("an ensemble needs at least one member")
        if any(hasattr(m, "member_count") or hasattr(m, "members") for m in members):
            raise ValueError("a member is itself an ensemble: give its members instead")
        defaults = model_arguments(NmpNetwork())
        # Models exported before some attributes existed lack them: they had the defaults.
        settings = [{name: getattr(m, name, default) for name, default in defaults.items()} for m in members]
        for name in list(defaults) + list(SHARED_ATTRIBUTES):
            values = [getattr(m, name, defaults.get(name)) for m in members]
            if any(v != values[0] for v in values):
                raise ValueError(f"the members differ in {name}: {values}")
        super().__init__(**settings[0])
        self.member_count = len(members)
        networks = [NmpNetwork(**settings[0]) for _ in members]
        for network, member in zip(networks, members):
            network.load_state_dict(member.state_dict())
        for name, module in list(self.named_modules()):
            if isinstance(module, nn.Linear):
                stacked = StackedLinear([n.get_submodule(name) for n in networks], isinstance(module, LinearRelu))
                self._replace(name, stacked)
            elif isinstance(module, Normaliser):
                for buffer in ("mean", "std"):
                    values = torch.stack([getattr(n.get_submodule(name), buffer) for n in networks]).unsqueeze(1)
                    setattr(module, buffer, values)

    def _replace(self, name: str, module: nn.Module) -> None:
        parent, _, child = name.rpartition(".")
        setattr(self.get_submodule(parent) if parent else self, child, module)

    def forward(self, detection: Tensor, track: Tensor, detection_edge: Tensor, track_edge: Tensor,
                edge_source: Tensor, edge_target: Tensor, track_edge_track: Tensor,
                track_edge_detection: Tensor) -> Tuple[Tensor, Tensor, Tensor]:
        """The members' mean probabilities of the last iteration."""
        last = self.logits(detection, track, detection_edge, track_edge, edge_source, edge_target,
                           track_edge_track, track_edge_detection, False)[-1]
        return torch.sigmoid(last[0]).mean(0), torch.sigmoid(last[1]).mean(0), torch.sigmoid(last[2]).mean(0)


def member_networks(ensemble: nn.Module) -> List[NmpNetwork]:
    """The members of an ensemble (a scripted file or an NmpEnsemble), each as its own network."""
    state: Dict[str, Tensor] = ensemble.state_dict()
    settings = model_arguments(ensemble)
    members = []
    for k in range(ensemble.member_count):
        network = NmpNetwork(**settings)
        member_state = {}
        for name, reference in network.state_dict().items():
            value = state[name][k]
            member_state[name] = value.t() if name.endswith("weight") else value.reshape(reference.shape)
        network.load_state_dict(member_state)
        members.append(network.eval())
    return members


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
    torch.jit.script(ensemble.eval()).save(str(out))
    out.with_suffix(".json").write_text(json.dumps(description, indent=2))
