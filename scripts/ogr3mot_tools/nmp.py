"""The neural message passing network of the paper (Sec. 3.2, Suppl. A.1), TorchScript-ready
and within the ops of libtorch 1.13 (linear, relu, _addmm_activation, cat, index_add_).

Inputs are the flat arrays of ogr3mot's TrackingGraph (include/ogr3mot/tracking_graph.h): the
feature layout is defined once in C++, and the model carries the schema version, its input
normalisation and the settings it was trained with, which the C++ loader checks.
(No `from __future__ import annotations` here: TorchScript 1.13 needs real annotations.)"""

import hashlib
from typing import List, Optional, Tuple

import torch
from torch import Tensor, nn

from .sequence import TRACKING_CLASSES

# The C++ side of these (include/ogr3mot/tracking_graph.h) is exported by the bindings;
# test/python/test_contract.py checks that both agree.
FEATURE_SCHEMA_VERSION = 1
DETECTION_DIM, TRACK_DIM, DETECTION_EDGE_DIM, TRACK_EDGE_DIM = 19, 15, 11, 3
CLASSES = list(TRACKING_CLASSES)
DETECTION_CLASS_COLUMN = 10  # first column of the one-hot class in detection features
DETECTION_CLASS_COLUMNS = slice(DETECTION_CLASS_COLUMN, DETECTION_CLASS_COLUMN + len(CLASSES))
# The model's eight inputs (graph fields) in the order of forward's arguments: four feature
# arrays (rows of the widths below), then four int64 index vectors.
MODEL_INPUTS = ("detection_features", "track_features", "detection_edge_features", "track_edge_features",
                "detection_edge_source", "detection_edge_target", "track_edge_track_node", "track_edge_detection")
FEATURE_WIDTHS = dict(zip(MODEL_INPUTS[:4], (DETECTION_DIM, TRACK_DIM, DETECTION_EDGE_DIM, TRACK_EDGE_DIM)))
EMBEDDING = 128


class LinearRelu(nn.Linear):
    """A linear layer and its ReLU. At inference one kernel (addmm with a ReLU epilogue; cuBLASLt
    on CUDA) instead of two: most of the network's layers are these, and on a GPU its time is
    the number of kernels."""

    def forward(self, x: Tensor) -> Tensor:
        if self.training:
            return torch.relu(nn.functional.linear(x, self.weight, self.bias))
        return torch._addmm_activation(self.bias, x, self.weight.t())


def mlp(sizes: List[int], last_relu: bool = True) -> nn.Sequential:
    layers: List[nn.Module] = []
    for k in range(len(sizes) - 1):
        if k < len(sizes) - 2 or last_relu:
            # The Identity holds the ReLU's place: parameter names stay those of (Linear, ReLU)
            # pairs, so models exported before the fused layer load into this network.
            layers += [LinearRelu(sizes[k], sizes[k + 1]), nn.Identity()]
        else:
            layers.append(nn.Linear(sizes[k], sizes[k + 1]))
    return nn.Sequential(*layers)


# Rows are the second-to-last dimension and features the last throughout the network, so the
# same code runs one model on (rows, features) and a stacked ensemble on (members, rows, features).
def rows(values: Tensor, index: Tensor) -> Tensor:
    return values.index_select(-2, index)


def scatter_sum(values: Tensor, index: Tensor, size: int) -> Tensor:
    """Sum of rows per target (zeros where a target gets none), fp32."""
    shape = list(values.shape)
    shape[-2] = size
    out = torch.zeros(shape, dtype=values.dtype, device=values.device)
    return out.index_add_(values.dim() - 2, index, values)


class Normaliser(nn.Module):
    """(x - mean) / std with statistics stored as buffers, so they travel inside the model."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("std", torch.ones(dim))

    def fit(self, x: Tensor) -> None:
        if x.numel() == 0:
            return
        self.mean.copy_(x.mean(0))
        self.std.copy_(x.std(0).clamp_min(1e-3) if x.size(0) > 1 else torch.ones_like(self.std))

    def forward(self, x: Tensor) -> Tensor:
        return (x - self.mean) / self.std


class NmpNetwork(nn.Module):
    """Encoders (hidden 64, 128) to 128-d embeddings; L iterations of edge updates N_DD, N_TD on
    [h_i, h_j, h_e, h_e0] (hidden 256, 256, 128), time-aware detection-node messages N_past,
    N_fut, N_track on [h_e, h_i, h_i0] summed per type and merged by one linear layer + ReLU,
    track-node messages N_T on [h_TD, h_T, h_T0] summed and passed through one linear layer N'_T;
    weights shared across iterations; classifier heads (hidden 128, 32, 8) on detection nodes,
    detection edges and track edges."""

    feature_schema_version: int
    window_frames: int
    iterations: int
    use_velocity: bool
    # Trained on detectors with and without velocities (their velocity features zero): the C++
    # loader then accepts it under a config without velocity too.
    velocity_optional: bool
    use_track_nodes: bool
    use_node_features: bool  # ablation "w/o node features": node inputs zeroed
    use_edge_features: bool  # ablation "w/o edge features": edge inputs zeroed
    # Option (not in Eq. 5 / 8): node updates also see the node's previous and initial embeddings,
    # so a detection without edges keeps its own features instead of one constant embedding.
    node_self_input: bool
    classes: List[str]
    training_info: str  # JSON: data, rate, commit and settings it was trained with (set by export)
    weights_sha256: str  # weights_digest() at export; the C++ loader recomputes it

    def __init__(self, iterations: int = 4, window_frames: int = 3, use_velocity: bool = True,
                 use_track_nodes: bool = True, use_node_features: bool = True,
                 use_edge_features: bool = True, node_self_input: bool = False,
                 velocity_optional: bool = False) -> None:
        super().__init__()
        self.feature_schema_version = FEATURE_SCHEMA_VERSION
        self.window_frames = window_frames
        self.iterations = iterations
        self.use_velocity = use_velocity
        self.velocity_optional = velocity_optional
        self.use_track_nodes = use_track_nodes
        self.use_node_features = use_node_features
        self.use_edge_features = use_edge_features
        self.node_self_input = node_self_input
        self.classes = list(CLASSES)
        self.training_info = "{}"
        self.weights_sha256 = ""
        e = EMBEDDING
        self.norm_detection = Normaliser(DETECTION_DIM)
        self.norm_track = Normaliser(TRACK_DIM)
        self.norm_detection_edge = Normaliser(DETECTION_EDGE_DIM)
        self.norm_track_edge = Normaliser(TRACK_EDGE_DIM)
        self.encode_detection = mlp([DETECTION_DIM, 64, 128, e])
        self.encode_track = mlp([TRACK_DIM, 64, 128, e])
        self.encode_detection_edge = mlp([DETECTION_EDGE_DIM, 64, 128, e])
        self.encode_track_edge = mlp([TRACK_EDGE_DIM, 64, 128, e])
        self.update_detection_edge = mlp([4 * e, 256, 256, 128, e])
        self.update_track_edge = mlp([4 * e, 256, 256, 128, e])
        self.message_past = mlp([3 * e, 256, 256, 128, e])
        self.message_future = mlp([3 * e, 256, 256, 128, e])
        self.message_track = mlp([3 * e, 256, 256, 128, e])
        self_inputs = 2 if node_self_input else 0
        self.update_detection = mlp([(3 + self_inputs) * e, e])
        self.message_to_track = mlp([3 * e, 256, 256, 128, e])
        self.update_track = nn.Linear((1 + self_inputs) * e, e)
        self.classify_detection = mlp([e, 128, 32, 8, 1], last_relu=False)
        self.classify_detection_edge = mlp([e, 128, 32, 8, 1], last_relu=False)
        self.classify_track_edge = mlp([e, 128, 32, 8, 1], last_relu=False)
        # He initialisation: with PyTorch's default the ~16 ReLU layers between input and logits
        # shrink activations and gradients to nothing, and every L >= 1 model learns only biases.
        for module in self.modules():
            if isinstance(module, nn.Linear):
                nn.init.kaiming_normal_(module.weight, nonlinearity="relu")
                nn.init.zeros_(module.bias)

    def logits_per_iteration(self, detection: Tensor, track: Tensor, detection_edge: Tensor,
                             track_edge: Tensor, edge_source: Tensor, edge_target: Tensor,
                             track_edge_track: Tensor, track_edge_detection: Tensor
                             ) -> List[Tuple[Tensor, Tensor, Tensor]]:
        """Classifier logits after every iteration (iteration 0 when L = 0), for training."""
        return self.logits(detection, track, detection_edge, track_edge, edge_source, edge_target,
                           track_edge_track, track_edge_detection, True)

    def logits(self, detection: Tensor, track: Tensor, detection_edge: Tensor, track_edge: Tensor,
               edge_source: Tensor, edge_target: Tensor, track_edge_track: Tensor, track_edge_detection: Tensor,
               every_iteration: bool) -> List[Tuple[Tensor, Tensor, Tensor]]:
        """Classifier logits after every iteration, or (inference) after the last one only."""
        num_detections, num_tracks = detection.size(-2), track.size(-2)
        detection, track = self.norm_detection(detection), self.norm_track(track)
        detection_edge, track_edge = self.norm_detection_edge(detection_edge), self.norm_track_edge(track_edge)
        if not self.use_node_features:
            detection, track = detection * 0.0, track * 0.0
        if not self.use_edge_features:
            detection_edge, track_edge = detection_edge * 0.0, track_edge * 0.0
        h_d0 = self.encode_detection(detection)
        h_t0 = self.encode_track(track)
        h_dd0 = self.encode_detection_edge(detection_edge)
        h_td0 = self.encode_track_edge(track_edge)
        h_d, h_t, h_dd, h_td = h_d0, h_t0, h_dd0, h_td0
        out: List[Tuple[Tensor, Tensor, Tensor]] = []
        for iteration in range(self.iterations):
            h_dd = self.update_detection_edge(
                torch.cat([rows(h_d, edge_source), rows(h_d, edge_target), h_dd, h_dd0], -1))
            h_td = self.update_track_edge(
                torch.cat([rows(h_t, track_edge_track), rows(h_d, track_edge_detection), h_td, h_td0], -1))
            # Time-aware: the later end of an edge hears its past, the earlier end its future.
            past = self.message_past(torch.cat([h_dd, rows(h_d, edge_target), rows(h_d0, edge_target)], -1))
            future = self.message_future(torch.cat([h_dd, rows(h_d, edge_source), rows(h_d0, edge_source)], -1))
            from_tracks = self.message_track(
                torch.cat([h_td, rows(h_d, track_edge_detection), rows(h_d0, track_edge_detection)], -1))
            if not self.use_track_nodes:
                from_tracks = from_tracks * 0.0
            detection_inputs = [scatter_sum(past, edge_target, num_detections),
                                scatter_sum(future, edge_source, num_detections),
                                scatter_sum(from_tracks, track_edge_detection, num_detections)]
            if self.node_self_input:
                detection_inputs += [h_d, h_d0]
            last = iteration == self.iterations - 1
            if every_iteration or not last:  # the last track-node update feeds no head
                to_tracks = self.message_to_track(
                    torch.cat([h_td, rows(h_t, track_edge_track), rows(h_t0, track_edge_track)], -1))
                track_inputs = [scatter_sum(to_tracks, track_edge_track, num_tracks)]
                if self.node_self_input:
                    track_inputs += [h_t, h_t0]
                h_t = self.update_track(torch.cat(track_inputs, -1))
            h_d = self.update_detection(torch.cat(detection_inputs, -1))
            if every_iteration or last:
                out.append((self.classify_detection(h_d).squeeze(-1), self.classify_detection_edge(h_dd).squeeze(-1),
                            self.classify_track_edge(h_td).squeeze(-1)))
        if self.iterations == 0:
            out.append((self.classify_detection(h_d).squeeze(-1), self.classify_detection_edge(h_dd).squeeze(-1),
                        self.classify_track_edge(h_td).squeeze(-1)))
        return out

    def forward(self, detection: Tensor, track: Tensor, detection_edge: Tensor, track_edge: Tensor,
                edge_source: Tensor, edge_target: Tensor, track_edge_track: Tensor,
                track_edge_detection: Tensor) -> Tuple[Tensor, Tensor, Tensor]:
        """Probabilities of the last iteration: detections, detection edges, track edges (the
        classifier heads run once, after the last iteration)."""
        last = self.logits(detection, track, detection_edge, track_edge, edge_source, edge_target,
                           track_edge_track, track_edge_detection, False)[-1]
        return torch.sigmoid(last[0]), torch.sigmoid(last[1]), torch.sigmoid(last[2])


def model_arguments(model: nn.Module) -> dict:
    """The constructor arguments of an NmpNetwork, from the network or from its exported file."""
    return {"iterations": model.iterations, "window_frames": model.window_frames,
            "use_velocity": model.use_velocity, "velocity_optional": model.velocity_optional,
            "use_track_nodes": model.use_track_nodes,
            "use_node_features": model.use_node_features, "use_edge_features": model.use_edge_features,
            "node_self_input": model.node_self_input}


def weights_digest(model: nn.Module) -> str:
    """SHA-256 over the state dict in name order: each entry's name (UTF-8), a zero byte, then its
    values as little-endian float32. NmpClassifier computes the same at load (nmp_classifier.cpp)."""
    digest = hashlib.sha256()
    for name, tensor in sorted(model.state_dict().items()):
        digest.update(name.encode() + b"\0")
        digest.update(tensor.detach().to("cpu", torch.float32).contiguous().numpy().astype("<f4").tobytes())
    return digest.hexdigest()


def focal_loss(logits: Tensor, labels: Tensor, gamma: float = 1.0, weights: Optional[Tensor] = None) -> Tensor:
    """Binary focal loss (Lin et al.) on logits, summed (each element times its weight, if
    given); the paper's 'beta = 1' is gamma = 1."""
    if logits.numel() == 0:
        return logits.sum()
    probability = torch.sigmoid(logits)
    bce = nn.functional.binary_cross_entropy_with_logits(logits, labels, reduction="none")
    p_true = probability * labels + (1 - probability) * (1 - labels)
    loss = (1 - p_true) ** gamma * bce
    return (loss * weights).sum() if weights is not None else loss.sum()


def graph_tensors(graph: dict) -> List[Tensor]:
    """The model's eight inputs (MODEL_INPUTS order) from a graph dict of the bindings (numpy arrays)."""
    return [torch.as_tensor(graph[name], dtype=torch.float32).reshape(-1, FEATURE_WIDTHS[name])
            if name in FEATURE_WIDTHS else torch.as_tensor(graph[name], dtype=torch.int64).reshape(-1)
            for name in MODEL_INPUTS]
