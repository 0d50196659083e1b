"""Scores nuScenes tracking results with the official devkit (TrackingEval, 'tracking_nips_2019')
and adds HOTA and IDF1 from trackeval on the same, devkit-filtered boxes (class ranges, boxes
without points), with a 3D centre-distance similarity."""
from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

# The devkit's TP threshold for tracking (centre distance, m): similarity 1 - d / 2 m.
SIMILARITY_DISTANCE_M = 2.0
SUMMARY_METRICS = ("amota", "amotp", "mota", "ids", "frag")
COUNT_METRICS = ("ids", "frag")


def _finite_or_none(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def _sequence_data(gt_frames: dict, pred_frames: dict, tracking_name: str) -> dict[str, Any]:
    """trackeval's per-sequence input for one class: ids per timestep and similarity matrices."""
    gt_id_of: dict[str, int] = {}
    pred_id_of: dict[str, int] = {}
    data: dict[str, Any] = {"gt_ids": [], "tracker_ids": [], "similarity_scores": [],
                            "num_gt_dets": 0, "num_tracker_dets": 0}
    for timestamp in sorted(gt_frames):
        gt = [b for b in gt_frames[timestamp] if b.tracking_name == tracking_name]
        pred = [b for b in pred_frames.get(timestamp, []) if b.tracking_name == tracking_name]
        gt_ids = np.array([gt_id_of.setdefault(b.tracking_id, len(gt_id_of)) for b in gt], dtype=int)
        pred_ids = np.array([pred_id_of.setdefault(b.tracking_id, len(pred_id_of)) for b in pred],
                            dtype=int)
        similarity = np.zeros((len(gt), len(pred)))
        if gt and pred:
            gt_xyz = np.array([b.translation for b in gt])
            pred_xyz = np.array([b.translation for b in pred])
            distance = np.linalg.norm(gt_xyz[:, None, :] - pred_xyz[None, :, :], axis=2)
            similarity = np.clip(1.0 - distance / SIMILARITY_DISTANCE_M, 0.0, 1.0)
        data["gt_ids"].append(gt_ids)
        data["tracker_ids"].append(pred_ids)
        data["similarity_scores"].append(similarity)
        data["num_gt_dets"] += len(gt)
        data["num_tracker_dets"] += len(pred)
    data["num_gt_ids"] = len(gt_id_of)
    data["num_tracker_ids"] = len(pred_id_of)
    return data


def hota_and_idf1(tracks_gt: dict, tracks_pred: dict, class_names: list[str]) -> dict[str, dict[str, float]]:
    """Per class HOTA and IDF1 over all scenes (trackeval's combine over sequences)."""
    from trackeval.metrics import HOTA, Identity

    with contextlib.redirect_stdout(io.StringIO()):  # trackeval prints its configuration
        hota_metric, identity_metric = HOTA(), Identity()
    out: dict[str, dict[str, float]] = {"hota": {}, "idf1": {}}
    for name in class_names:
        hota_per_scene, identity_per_scene = {}, {}
        for scene, gt_frames in tracks_gt.items():
            data = _sequence_data(gt_frames, tracks_pred.get(scene, {}), name)
            if data["num_gt_dets"] == 0 and data["num_tracker_dets"] == 0:
                continue
            with contextlib.redirect_stdout(io.StringIO()):
                hota_per_scene[scene] = hota_metric.eval_sequence(data)
                identity_per_scene[scene] = identity_metric.eval_sequence(data)
        if not any(d["HOTA_TP"].sum() + d["HOTA_FN"].sum() > 0 for d in hota_per_scene.values()):
            continue  # no ground truth of this class
        combined = hota_metric.combine_sequences(hota_per_scene)
        out["hota"][name] = float(np.mean(combined["HOTA"]))
        out["idf1"][name] = float(identity_metric.combine_sequences(identity_per_scene)["IDF1"])
    return out


def confirmed_boxes_only(results: Path, out: Path) -> Path:
    """Writes `results` without the boxes whose 'confirmed' key is false (what the tracker
    nodelet publishes by default) to `out`; boxes without the key count as confirmed."""
    data = json.loads(Path(results).read_text())
    data["results"] = {token: [b for b in boxes if b.get("confirmed", True)]
                       for token, boxes in data["results"].items()}
    out.write_text(json.dumps(data))
    return out


def evaluate_tracking(results: Path, dataroot: Path, version: str, split: str,
                      output_dir: Path, verbose: bool = False, confirmed_only: bool = False) -> dict[str, Any]:
    """Runs the devkit and trackeval; returns {'overall': {...}, 'per_class': {cls: {...}}}.
    confirmed_only: scores only the confirmed boxes (a copy in output_dir)."""
    from nuscenes.eval.common.config import config_factory
    from nuscenes.eval.tracking.evaluate import TrackingEval

    output_dir.mkdir(parents=True, exist_ok=True)
    if confirmed_only:
        results = confirmed_boxes_only(results, output_dir / "confirmed_results.json")
    if not any(json.loads(Path(results).read_text())["results"].values()):
        return no_tracks_metrics(results, split, version)
    config = config_factory("tracking_nips_2019")
    sink = contextlib.nullcontext() if verbose else contextlib.redirect_stdout(io.StringIO())
    with sink:
        evaluation = TrackingEval(config, str(results), eval_set=split, output_dir=str(output_dir / "devkit"),
                                  nusc_version=version, nusc_dataroot=str(dataroot), verbose=verbose)
        summary = evaluation.main(render_curves=False)
    classes = list(config.tracking_names)
    extra = hota_and_idf1(evaluation.tracks_gt, evaluation.tracks_pred, classes)

    per_class: dict[str, dict[str, Any]] = {}
    for name in classes:
        amota = summary["label_metrics"]["amota"].get(name)
        if amota is None or not math.isfinite(amota):
            continue  # no ground truth of this class in the split
        per_class[name] = {m: _finite_or_none(summary["label_metrics"][m][name]) for m in SUMMARY_METRICS}
        per_class[name]["hota"] = extra["hota"].get(name)
        per_class[name]["idf1"] = extra["idf1"].get(name)
    overall = {m: _finite_or_none(summary[m]) for m in SUMMARY_METRICS}
    overall["hota"] = float(np.mean(list(extra["hota"].values()))) if extra["hota"] else None
    overall["idf1"] = float(np.mean(list(extra["idf1"].values()))) if extra["idf1"] else None
    return {"overall": overall, "per_class": per_class, "split": split, "version": version,
            "results": str(results)}


def no_tracks_metrics(results: Path, split: str, version: str) -> dict[str, Any]:
    """A submission without a single box (the devkit crashes on it): what a tracker that
    reports nothing scores, AMOTP at the devkit's worst value (2 m)."""
    overall = {"amota": 0.0, "amotp": 2.0, "mota": 0.0, "ids": 0, "frag": 0, "hota": 0.0, "idf1": 0.0}
    return {"overall": overall, "per_class": {}, "split": split, "version": version, "results": str(results),
            "note": "no tracks at all"}


def markdown_table(metrics: dict[str, Any]) -> str:
    columns = ("amota", "amotp", "mota", "ids", "frag", "hota", "idf1")
    lines = ["| class | " + " | ".join(c.upper() for c in columns) + " |",
             "|---" * (len(columns) + 1) + "|"]

    def cell(column: str, value: Any) -> str:
        if value is None:
            return "n/a"
        return f"{value:.0f}" if column in COUNT_METRICS else f"{value:.3f}"

    for name, row in [*metrics["per_class"].items(), ("**overall**", metrics["overall"])]:
        lines.append(f"| {name} | " + " | ".join(cell(c, row.get(c)) for c in columns) + " |")
    return "\n".join(lines) + "\n"


def plot_per_class(metrics: dict[str, Any], path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(metrics["per_class"])
    fig, ax = plt.subplots(figsize=(max(4, 1.4 * len(names) + 2), 3.5))
    width = 0.25
    for k, metric in enumerate(("amota", "hota", "idf1")):
        values = [metrics["per_class"][n].get(metric) or 0.0 for n in names]
        ax.bar(np.arange(len(names)) + (k - 1) * width, values, width, label=metric.upper())
    ax.set_xticks(np.arange(len(names)), names)
    ax.set_ylim(0, 1)
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_report(metrics: dict[str, Any], output_dir: Path, title: str) -> None:
    output_dir.mkdir(parents=True, exist_ok=True)
    with open(output_dir / "metrics.json", "w") as f:
        json.dump(metrics, f, indent=2)
    (output_dir / "metrics.md").write_text(markdown_table(metrics))
    plot_per_class(metrics, output_dir / "per_class.png", title)
