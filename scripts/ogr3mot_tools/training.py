"""Training of the NMP network on graphs from the C++ core (ogr3mot_py): batching, the focal loss
at every iteration, normalisation statistics, export to TorchScript."""
import argparse
import csv
import json
import math
import random
import subprocess
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import torch
from tqdm import tqdm

from .nmp import (CLASSES, DETECTION_CLASS_COLUMNS, DETECTION_DIM, DETECTION_EDGE_DIM, MODEL_INPUTS, TRACK_DIM,
                  TRACK_EDGE_DIM, NmpNetwork, focal_loss, graph_tensors, model_arguments, weights_digest)

Graph = Dict[str, np.ndarray]


@dataclass
class TrainingConfig:
    iterations: int = 4            # L (not given in the paper: chosen by experiment)
    epochs: int = 4                # paper: 4
    batch_size: int = 16           # paper: 16 graphs
    learning_rate: float = 5e-4    # paper: 0.0005, Adam
    weight_decay: float = 0.01     # paper: 0.01
    # Decoupled decay (AdamW: w <- w (1 - lr wd) beside the Adam step). Coupled decay (Adam's own
    # weight_decay, an L2 term in the gradient that Adam rescales) drove 42 % of the weights of
    # the first shipped models to |w| < 1e-4; kept as an ablation.
    decoupled_weight_decay: bool = True
    focal_gamma: float = 1.0       # paper: focal loss with "beta" = 1
    use_focal_loss: bool = True
    # "constant" (the paper) or "cosine": the rate falls from learning_rate to 0 over the run,
    # so the last weights are not one noisy step of a constant-rate walk.
    lr_schedule: str = "constant"
    # Per-class loss weights (count_mean / count_class) ** power over the detections of the
    # first epoch, scaled to mean 1 per detection; an edge takes its detection's class.
    # 0 = every element alike (the paper). Cars outnumber pedestrians and cyclists many times.
    class_balance_power: float = 0.0
    # Per-class prior balance: per head, positives and negatives of each class weighted so that
    # the class's positive rate becomes the head's pooled rate (power 1; 0 = off, between: a
    # partial move), scaled to mean 1 per element. Without it the model learns each class's
    # precision in the training sequences as a prior (3 % true pedestrian detections in one fold,
    # 23 % on kitti_val) and rejects a class whose prior is low there.
    prior_balance_power: float = 0.0
    # Weight averaging (SWA): from this fraction of the run on, the weights after every step are
    # averaged, and the average is the trained model. 1 = off (the last step's weights). The
    # last step of a constant-rate run is one noisy point of a walk whose seed decides much.
    average_from: float = 1.0
    seed: int = 0


@dataclass
class TrainingLog:
    """What a run found and measured (the settings stay in TrainingConfig)."""
    class_weights: List[float] = field(default_factory=list)  # per CLASSES entry; empty = all alike
    # Per head, per CLASSES entry: [weight of negatives, weight of positives]; empty = off.
    prior_weights: List[List[List[float]]] = field(default_factory=list)
    history: List[float] = field(default_factory=list)  # mean loss per epoch
    # Per epoch, per head (detection, detection_edge, track_edge): accuracy, precision and recall
    # at the 0.5 threshold, measured on that epoch's graphs after the epoch.
    head_metrics: List[Dict[str, Dict[str, float]]] = field(default_factory=list)


# The paper's augmentations at its defaults (Sec. 3.3), plus ours (drop_all_tracks, off).
DEFAULT_AUGMENTATION = {"drop_detection": 0.1, "position_noise": 0.1, "end_object": 0.1, "drop_track": 0.1,
                        "drop_all_tracks": 0.0}


@dataclass
class GraphRecipe:
    """How the training graphs of a sequence are made: the pipeline config, the stage-one
    driver(s) or the stage-two model, the augmentation (None: graphs as they are) and the seed."""
    config: Path
    augmentation: Optional[Dict[str, float]] = field(default_factory=lambda: dict(DEFAULT_AUGMENTATION))
    driver: str = "heuristic"
    driver_model: Optional[Path] = None
    seed: int = 0


HEADS = ("detection", "detection_edge", "track_edge")

# The node set each index input points into: its values shift when graphs are merged.
INDEX_NODE_SET = {"detection_edge_source": "detection", "detection_edge_target": "detection",
                  "track_edge_track_node": "track", "track_edge_detection": "detection"}


def collate(graphs: Sequence[Graph]) -> tuple:
    """One disjoint graph from many: node indices of each graph shifted past the previous ones."""
    parts = [graph_tensors(g) for g in graphs]
    offsets = {"detection": 0, "track": 0}
    inputs: List[List[torch.Tensor]] = [[] for _ in MODEL_INPUTS]
    for p in parts:
        for k, name in enumerate(MODEL_INPUTS):
            inputs[k].append(p[k] + offsets[INDEX_NODE_SET[name]] if name in INDEX_NODE_SET else p[k])
        offsets["detection"] += p[0].size(0)
        offsets["track"] += p[1].size(0)
    merged = [torch.cat(x, 0) for x in inputs]
    labels = [torch.cat([torch.as_tensor(g[name], dtype=torch.float32) for g in graphs])
              for name in ("label_detection", "label_detection_edge", "label_track_edge")]
    return merged, labels


def fit_normalisers(model: NmpNetwork, graphs: Sequence[Graph]) -> None:
    for normaliser, name, dim in ((model.norm_detection, "detection_features", DETECTION_DIM),
                                  (model.norm_track, "track_features", TRACK_DIM),
                                  (model.norm_detection_edge, "detection_edge_features", DETECTION_EDGE_DIM),
                                  (model.norm_track_edge, "track_edge_features", TRACK_EDGE_DIM)):
        rows = [torch.as_tensor(g[name], dtype=torch.float32).reshape(-1, dim) for g in graphs]
        normaliser.fit(torch.cat(rows, 0))


def detection_classes(detection_features: torch.Tensor) -> torch.Tensor:
    return detection_features[:, DETECTION_CLASS_COLUMNS].argmax(1)


def class_weights(graphs: Sequence[Graph], power: float) -> List[float]:
    """(count_mean / count_class) ** power per class present, scaled so that the mean weight
    over all detections is 1; classes absent from the graphs get weight 1."""
    rows = [torch.as_tensor(g["detection_features"], dtype=torch.float32).reshape(-1, DETECTION_DIM)
            for g in graphs]
    counts = torch.bincount(detection_classes(torch.cat(rows, 0)), minlength=len(CLASSES)).double()
    present = counts > 0
    weights = torch.ones(len(CLASSES), dtype=torch.float64)
    weights[present] = (counts[present].mean() / counts[present]) ** power
    weights[present] *= counts[present].sum() / (weights[present] * counts[present]).sum()
    return weights.tolist()


def element_classes(inputs: List[torch.Tensor]) -> List[torch.Tensor]:
    """Class of each detection, detection edge (its source's) and track edge (its detection's)."""
    per_detection = detection_classes(inputs[MODEL_INPUTS.index("detection_features")])
    return [per_detection, per_detection[inputs[MODEL_INPUTS.index("detection_edge_source")]],
            per_detection[inputs[MODEL_INPUTS.index("track_edge_detection")]]]


def prior_weights(graphs: Sequence[Graph], power: float) -> List[List[List[float]]]:
    """Per head and class, [negative, positive] weights ((pooled rate / class rate) ** power for
    positives, the same with the negative rates for negatives), scaled to mean 1 per element of
    the head; a class without positives or without negatives keeps weight 1."""
    totals = torch.zeros(len(HEADS), len(CLASSES), dtype=torch.float64)
    positives = torch.zeros_like(totals)
    for g in graphs:
        inputs, labels = collate([g])
        for head, (classes, target) in enumerate(zip(element_classes(inputs), labels)):
            totals[head] += torch.bincount(classes, minlength=len(CLASSES)).double()
            positives[head] += torch.bincount(classes[target >= 0.5], minlength=len(CLASSES)).double()
    tables = []
    for total, positive in zip(totals, positives):
        rate = positive / total.clamp(min=1)
        pooled = positive.sum() / total.sum().clamp(min=1)
        mixed = (positive > 0) & (positive < total)
        weights = torch.ones(len(CLASSES), 2, dtype=torch.float64)
        weights[mixed, 0] = ((1 - pooled) / (1 - rate[mixed])) ** power
        weights[mixed, 1] = (pooled / rate[mixed]) ** power
        mass = ((total - positive) * weights[:, 0] + positive * weights[:, 1]).sum()
        if mass > 0:
            weights *= total.sum() / mass
        tables.append(weights.tolist())
    return tables


def element_weights(inputs: List[torch.Tensor], labels: List[torch.Tensor], class_table: Sequence[float],
                    prior_table: Sequence) -> List[Optional[torch.Tensor]]:
    """Loss weight of each element of each head from the per-class weights and the per-class,
    per-label prior weights; None for a head when both are off (all alike)."""
    weights: List[Optional[torch.Tensor]] = [None] * len(HEADS)
    if not class_table and not prior_table:
        return weights
    for head, (classes, target) in enumerate(zip(element_classes(inputs), labels)):
        weight = torch.ones(classes.shape, dtype=torch.float32, device=classes.device)
        if class_table:
            weight = weight * torch.tensor(list(class_table), dtype=torch.float32, device=classes.device)[classes]
        if prior_table:
            table = torch.tensor(prior_table[head], dtype=torch.float32, device=classes.device)
            weight = weight * table[classes, (target >= 0.5).long()]
        weights[head] = weight
    return weights


def batch_loss(model: NmpNetwork, inputs: List[torch.Tensor], labels: List[torch.Tensor],
               config: TrainingConfig, class_weights: Sequence[float] = (),
               prior_weights: Sequence = ()) -> torch.Tensor:
    """Loss of every classification at every iteration (Sec. 3.2), each task normalised by its
    element count; class_weights (per CLASSES entry) weight each element by its class,
    prior_weights (per head, class and label) by its class and label."""
    total = torch.zeros((), device=inputs[0].device)
    per_iteration = model.logits_per_iteration(*inputs)
    weights = element_weights(inputs, labels, class_weights, prior_weights)
    for logits in per_iteration:
        for output, target, weight in zip(logits, labels, weights):
            if target.numel() == 0:
                continue
            if config.use_focal_loss:
                loss = focal_loss(output, target, config.focal_gamma, weight)
            else:
                loss = torch.nn.functional.binary_cross_entropy_with_logits(output, target, weight=weight,
                                                                            reduction="sum")
            total = total + loss / target.numel()
    return total / len(per_iteration)


def scheduled_rate(config: TrainingConfig, progress: float) -> float:
    """Learning rate at progress in [0, 1) of the run."""
    if config.lr_schedule == "cosine":
        return config.learning_rate * 0.5 * (1.0 + math.cos(math.pi * progress))
    return config.learning_rate



@torch.no_grad()
def head_metrics(model: NmpNetwork, graphs: Sequence[Graph], batch_size: int,
                 device: str) -> Dict[str, Dict[str, float]]:
    """Accuracy, precision and recall of each head at 0.5 over the graphs."""
    counts = {head: [0, 0, 0, 0] for head in HEADS}  # tp, fp, fn, tn
    model.eval()
    for start in range(0, len(graphs), batch_size):
        inputs, labels = collate(graphs[start:start + batch_size])
        outputs = model(*[x.to(device) for x in inputs])
        for head, output, target in zip(HEADS, outputs, labels):
            predicted = output.cpu() >= 0.5
            actual = target >= 0.5
            c = counts[head]
            c[0] += int((predicted & actual).sum())
            c[1] += int((predicted & ~actual).sum())
            c[2] += int((~predicted & actual).sum())
            c[3] += int((~predicted & ~actual).sum())
    model.train()
    metrics = {}
    for head, (tp, fp, fn, tn) in counts.items():
        total = tp + fp + fn + tn
        metrics[head] = {"accuracy": (tp + tn) / total if total else float("nan"),
                         "precision": tp / (tp + fp) if tp + fp else float("nan"),
                         "recall": tp / (tp + fn) if tp + fn else float("nan")}
    return metrics


def train(model: NmpNetwork, graphs_of_epoch: Callable[[int], List[Graph]], config: TrainingConfig,
          device: str = "cpu", checkpoints: Optional[Path] = None,
          provenance: Optional[dict] = None) -> Tuple[NmpNetwork, TrainingLog]:
    """graphs_of_epoch(e) gives the (freshly augmented) graphs of epoch e. With a checkpoints
    folder, every epoch ends with a checkpoint (carrying the provenance, for export) and a
    training_log.csv row there, and a run that finds a checkpoint resumes after its epoch with
    the same result as an unbroken run. Returns the trained model and the run's log."""
    torch.manual_seed(config.seed)
    random.seed(config.seed)
    torch.set_flush_denormal(True)  # denormals slow CPU training about tenfold (see export)
    model.to(device).train()
    optimiser = make_optimiser(model, config)
    log = TrainingLog()
    average = None
    start_epoch, first = 0, None
    if checkpoints is not None and (checkpoints / CHECKPOINT).exists():
        log, average = resume(checkpoints / CHECKPOINT, model, optimiser)  # normalisers included
        start_epoch = len(log.history)
        print(f"resumed from {checkpoints / CHECKPOINT} after epoch {start_epoch}")
    else:
        first = graphs_of_epoch(0)
        fit_normalisers(model, first)
        if config.class_balance_power:
            log.class_weights = class_weights(first, config.class_balance_power)
            print("class weights: " + ", ".join(f"{c} {w:.2f}" for c, w in zip(CLASSES, log.class_weights)))
        if config.prior_balance_power:
            log.prior_weights = prior_weights(first, config.prior_balance_power)
            for head, table in zip(HEADS, log.prior_weights):
                print(f"prior weights {head} (negative/positive): "
                      + ", ".join(f"{c} {n:.2f}/{p:.2f}" for c, (n, p) in zip(CLASSES, table)))
    for epoch in range(start_epoch, config.epochs):
        graphs = first if epoch == 0 and first is not None else graphs_of_epoch(epoch)
        graphs = [g for g in graphs if len(g["detection_features"]) > 0]
        random.shuffle(graphs)
        losses = []
        batches = range(0, len(graphs), config.batch_size)
        for step, start in enumerate(tqdm(batches, desc=f"epoch {epoch + 1}/{config.epochs}", leave=False)):
            for group in optimiser.param_groups:
                group["lr"] = scheduled_rate(config, (epoch + step / len(batches)) / config.epochs)
            inputs, labels = collate(graphs[start:start + config.batch_size])
            inputs = [x.to(device) for x in inputs]
            labels = [y.to(device) for y in labels]
            loss = batch_loss(model, inputs, labels, config, log.class_weights, log.prior_weights)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            losses.append(float(loss))
            if (epoch + (step + 1) / len(batches)) / config.epochs > config.average_from:
                if average is None:  # made after the normalisers are fitted: it copies them
                    average = torch.optim.swa_utils.AveragedModel(model)
                average.update_parameters(model)
        log.history.append(float(np.mean(losses)) if losses else float("nan"))
        log.head_metrics.append(head_metrics(model, graphs, config.batch_size, device))
        summary = ", ".join(f"{head} acc {m['accuracy']:.3f} P {m['precision']:.3f} R {m['recall']:.3f}"
                            for head, m in log.head_metrics[-1].items())
        print(f"epoch {epoch + 1}: mean loss {log.history[-1]:.4f} over {len(losses)} batches; {summary}")
        if checkpoints is not None:
            save_checkpoint(checkpoints / CHECKPOINT, model, optimiser, config, log, provenance, average)
            write_log(checkpoints / "training_log.csv", log)
    if average is not None:
        model.load_state_dict(average.module.state_dict())
    return model.cpu().eval(), log


def make_optimiser(model: NmpNetwork, config: TrainingConfig) -> torch.optim.Optimizer:
    kind = torch.optim.AdamW if config.decoupled_weight_decay else torch.optim.Adam
    return kind(model.parameters(), lr=config.learning_rate, weight_decay=config.weight_decay)


CHECKPOINT = "checkpoint.pt"


def save_checkpoint(path: Path, model: NmpNetwork, optimiser: Optional[torch.optim.Optimizer],
                    config: TrainingConfig, log: TrainingLog, extra: Optional[dict] = None,
                    average: Optional[torch.optim.swa_utils.AveragedModel] = None) -> None:
    """Everything an interrupted run needs to go on, and everything export needs (the model's
    constructor arguments and weights), so a model trained elsewhere is exported here."""
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {"model": model.state_dict(), "model_arguments": model_arguments(model),
             "optimiser": optimiser.state_dict() if optimiser is not None else None,
             "config": asdict(config), "log": asdict(log), "python_random": random.getstate(),
             "torch_random": torch.get_rng_state(), "extra": extra or {},
             "average": average.state_dict() if average is not None else None}
    partial = path.with_suffix(".partial")
    torch.save(state, partial)
    partial.replace(path)  # a run killed while writing leaves the last good checkpoint


def load_checkpoint(path: Path) -> dict:
    return torch.load(path, map_location="cpu", weights_only=False)


def config_and_log(state: dict) -> Tuple[TrainingConfig, TrainingLog]:
    """A checkpoint's settings and log; checkpoints written before the two were kept apart carry
    the log's fields inside the config."""
    settings = dict(state["config"])
    moved = {name: settings.pop(name) for name in ("class_weights", "history", "head_metrics") if name in settings}
    return TrainingConfig(**settings), TrainingLog(**state.get("log", moved))


def resume(path: Path, model: NmpNetwork,
           optimiser: torch.optim.Optimizer) -> Tuple[TrainingLog, Optional[torch.optim.swa_utils.AveragedModel]]:
    """Restores a checkpoint of the same run; returns its log (one entry per epoch done) and its
    weight average so far (None before averaging starts)."""
    state = load_checkpoint(path)
    if state["model_arguments"] != model_arguments(model):
        raise SystemExit(f"{path} is of another model ({state['model_arguments']}); use another folder")
    model.load_state_dict(state["model"])
    optimiser.load_state_dict(state["optimiser"])
    random.setstate(state["python_random"])
    torch.set_rng_state(state["torch_random"])
    average = None
    if state.get("average") is not None:
        average = torch.optim.swa_utils.AveragedModel(model)
        average.load_state_dict(state["average"])
    return config_and_log(state)[1], average


def model_from_checkpoint(path: Path) -> Tuple[NmpNetwork, TrainingConfig, TrainingLog, dict]:
    state = load_checkpoint(path)
    arguments = {"velocity_optional": False, **state["model_arguments"]}
    model = NmpNetwork(**arguments)
    model.load_state_dict(state["model"])
    config, log = config_and_log(state)
    return model.eval(), config, log, state["extra"]


def write_log(path: Path, log: TrainingLog) -> None:
    """One row per epoch: mean loss and each head's accuracy, precision and recall."""
    columns = ["epoch", "loss"] + [f"{head}_{m}" for head in HEADS for m in ("accuracy", "precision", "recall")]
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for epoch, (loss, metrics) in enumerate(zip(log.history, log.head_metrics), 1):
            writer.writerow([epoch, f"{loss:.6f}"] + [f"{metrics[h][m]:.6f}" for h in HEADS
                                                      for m in ("accuracy", "precision", "recall")])


def export(model: NmpNetwork, path: Path, config: TrainingConfig, extra: dict,
           log: Optional[TrainingLog] = None) -> None:
    """TorchScript file plus a JSON sidecar describing how it was trained (with the run's log);
    the same description, without the per-epoch log, travels inside the model as its
    training_info attribute. Denormal weights (weight decay leaves many) are set to zero: on
    CPUs they slow every matrix product about tenfold."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with torch.no_grad():
        for parameter in model.parameters():
            parameter[parameter.abs() < torch.finfo(torch.float32).tiny] = 0.0
    info = {**extra, **asdict(config), **model_arguments(model),
            "feature_schema_version": model.feature_schema_version, "torch_version": torch.__version__}
    info.setdefault("commit", source_commit())
    info["class_weights"] = log.class_weights if log else []
    info["prior_weights"] = log.prior_weights if log else []
    model.training_info = json.dumps(info)
    if log:
        info.update(history=log.history, head_metrics=log.head_metrics)
    model.weights_sha256 = weights_digest(model)
    torch.jit.script(model).save(str(path))
    path.with_suffix(".json").write_text(json.dumps(info, indent=2))


def rescript(source: Path, out: Path) -> NmpNetwork:
    """An exported model's weights and attributes in today's network code: the same weights (the
    same digest) with today's forward, e.g. to move a shipped model onto a faster inference path
    without retraining. The JSON sidecar is copied."""
    exported = torch.jit.load(str(source), map_location="cpu")
    info = json.loads(source.with_suffix(".json").read_text())
    defaults = model_arguments(NmpNetwork())
    model = NmpNetwork(**{name: info.get(name, value) for name, value in defaults.items()})
    model.load_state_dict(exported.state_dict())
    model.training_info = exported.training_info
    model.weights_sha256 = weights_digest(model)
    recorded = getattr(exported, "weights_sha256", "")  # models exported before digests have none
    if recorded and model.weights_sha256 != recorded:
        raise ValueError(f"{source}: the weights changed in re-scripting (digest {model.weights_sha256[:12]}..., "
                         f"recorded {recorded[:12]}...)")
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.jit.script(model.eval()).save(str(out))
    out.with_suffix(".json").write_text(source.with_suffix(".json").read_text())
    return model


def source_commit() -> str:
    """The project's git commit (with '-dirty' for uncommitted changes), or 'unknown'."""
    root = Path(__file__).resolve().parents[2]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                                check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


def frame_rate_hz(files: Sequence[Path]) -> float:
    """Median frame rate of the training sequences (the rate a model is trained at)."""
    gaps = []
    for path in files:
        stamps = [frame["timestamp"] for frame in json.loads(path.read_text())["frames"]]
        gaps += [b - a for a, b in zip(stamps, stamps[1:]) if b > a]
    return round(1.0 / float(np.median(gaps)), 3) if gaps else float("nan")


def graph_sources(files: Sequence[Path], recipe: GraphRecipe) -> dict:
    """Where a model's graphs came from, for its metadata."""
    with_velocity = [bool(json.loads(f.read_text())["detector"]["has_velocity"]) for f in files]
    sources = {"sequences": [f.stem for f in files], "config": str(recipe.config),
               "frame_rate_hz": frame_rate_hz(files),
               "use_velocity": any(with_velocity), "velocity_optional": any(with_velocity) and not all(with_velocity),
               "augmentation": recipe.augmentation is not None, "commit": source_commit(), "stage": 1,
               "driver": recipe.driver}
    if recipe.driver_model:
        driver = json.loads(torch.jit.load(str(recipe.driver_model)).training_info)
        sources.update(stage=2, driver_model=str(recipe.driver_model), driver_commit=driver.get("commit", "unknown"))
    return sources


def add_graph_arguments(parser: argparse.ArgumentParser) -> None:
    """The options that say which graphs to make (shared by train.py and export_graphs.py)."""
    parser.add_argument("--sequences", type=Path, help="folder of training sequence files")
    parser.add_argument("--split", default=None, help="only this split's scenes (see --splits-file)")
    parser.add_argument("--splits-file", type=Path, default=None, help="splits.json naming each split's scenes")
    parser.add_argument("--config", type=Path, help="pipeline YAML the model will run with")
    parser.add_argument("--no-augmentation", action="store_true", help="graphs as they are")
    parser.add_argument("--drop-detection", type=float, default=DEFAULT_AUGMENTATION["drop_detection"],
                        help="augmentation: P(detection removed)")
    parser.add_argument("--position-noise", type=float, default=DEFAULT_AUGMENTATION["position_noise"],
                        help="augmentation: xy noise std (m)")
    parser.add_argument("--end-object", type=float, default=DEFAULT_AUGMENTATION["end_object"],
                        help="augmentation: P(an object's detections stop at a random time)")
    parser.add_argument("--drop-track", type=float, default=DEFAULT_AUGMENTATION["drop_track"],
                        help="augmentation: P(a track is left out of a graph, its detections kept)")
    parser.add_argument("--drop-all-tracks", type=float, default=DEFAULT_AUGMENTATION["drop_all_tracks"],
                        help="augmentation: P(a graph loses every track, as at a sequence start)")
    parser.add_argument("--driver", default="heuristic",
                        help="stage one: which classifier drives the tracker that makes the graphs (labels always "
                             "come from the ground truth): 'oracle' (tracks only of real objects: the paper), "
                             "'heuristic' (the tracks a real tracker holds, false and fragmented ones included), "
                             "or a comma-separated list taken in turn per sequence and epoch (default: heuristic)")
    parser.add_argument("--seed", type=int, default=0, help="seed of augmentation, shuffling and weights")
    parser.add_argument("--driver-model", type=Path, default=None,
                        help="stage two: this (stage-one) model drives the tracker, so the graphs hold the "
                             "tracks it makes itself, false-positive and fragmented ones included "
                             "(default: the oracle drives: stage one)")


def graph_recipe(args: argparse.Namespace) -> GraphRecipe:
    """The recipe that add_graph_arguments' options give."""
    augmentation = None if args.no_augmentation else {name: getattr(args, name) for name in DEFAULT_AUGMENTATION}
    return GraphRecipe(config=args.config, augmentation=augmentation, driver=args.driver,
                       driver_model=args.driver_model, seed=args.seed)


def training_files(sequences: Path, split: Optional[str] = None, splits_file: Optional[Path] = None) -> List[Path]:
    """The sequence files of a folder, or of one split of it (splits_file names each split's scenes)."""
    files = sorted(sequences.glob("*.json"))
    if split:
        scenes = set(json.loads(splits_file.read_text())[split])
        files = [f for f in files if f.stem in scenes]
    if not files:
        raise SystemExit("no training sequences")
    return files


DRIVERS = ("oracle", "heuristic")


def stage_one_drivers(text: str) -> List[str]:
    drivers = [d.strip() for d in text.split(",")]
    unknown = [d for d in drivers if d not in DRIVERS]
    if unknown or not drivers:
        raise SystemExit(f"--driver: unknown driver(s) {unknown}; choose from {', '.join(DRIVERS)}")
    return drivers


def epoch_graphs(files: Sequence[Path], recipe: GraphRecipe, epoch: int) -> List[Graph]:
    """The graphs of one epoch (stage one, or stage two with the recipe's driver model), augmented
    with seeds fixed by (seed, epoch, file); stage one's drivers are taken in turn per (file, epoch)."""
    import ogr3mot_py

    drivers = stage_one_drivers(recipe.driver)
    graphs: List[Graph] = []
    for k, path in enumerate(files):
        seed = recipe.seed * 100000 + epoch * 1000 + k
        augmentation = ogr3mot_py.Augmentation(seed=seed)
        if recipe.augmentation is not None:
            a = recipe.augmentation
            augmentation = ogr3mot_py.Augmentation(a["drop_detection"], a["position_noise"], a["end_object"],
                                                   a["drop_track"], seed, a["drop_all_tracks"])
        graphs += ogr3mot_py.generate_graphs(str(path), str(recipe.config), augmentation,
                                             model=str(recipe.driver_model or ""),
                                             driver=drivers[(k + epoch) % len(drivers)])
    return graphs
