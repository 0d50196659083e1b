#!/usr/bin/env python3
"""Measures the track-edge shortcut of a training recipe: P(true | track edge), P(true | no track
edge) and the model's recall of real detections without a track edge, on the recipe's training
graphs (its driver and augmentation, epoch 0) and on the graphs the tracker builds at inference
(driven by the model itself, and by the heuristic classifier for reference), all labelled from the
ground truth. The gap between training and inference rows is what a recipe has to close.

Example (KITTI, a model trained with the default recipe):
  scripts/measure_shortcut.py --sequences /tmp/kitti/sequences --split kitti_train \\
      --splits-file /tmp/kitti/nuscenes/v1.0-kitti/splits.json --config config/tracker_kitti.yaml \\
      --model /tmp/kitti_L2.pt --driver heuristic
Give the same graph options (--driver, --drop-track, --driver-model, ...) the model was trained
with. Needs the bindings (ogr3mot_py) of a built workspace on PYTHONPATH."""
import argparse
import sys
from pathlib import Path

import numpy as np

from ogr3mot_tools.shortcut import TABLE_HEADER, shortcut_statistics
from ogr3mot_tools.training import add_graph_arguments, epoch_graphs, graph_recipe, training_files


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_graph_arguments(parser)
    parser.add_argument("--model", type=Path, required=True, help="TorchScript model to measure")
    parser.add_argument("--node-threshold", type=float, default=0.5, help="detection score counted as recalled")
    args = parser.parse_args()

    import ogr3mot_py
    import torch

    files = training_files(args.sequences, args.split, args.splits_file)
    scripted = torch.jit.load(str(args.model))
    classifier = ogr3mot_py.NmpClassifier(str(args.model), "cpu", int(scripted.window_frames),
                                          bool(scripted.use_velocity))

    def scorer(graph: dict) -> np.ndarray:
        return np.asarray(classifier.classify(graph)["detection"])

    def inference_graphs(**driver: str) -> list:
        return [g for path in files
                for g in ogr3mot_py.generate_graphs(str(path), str(args.config), ogr3mot_py.Augmentation(), **driver)]

    training_name = f"stage two, driven by {args.driver_model}" if args.driver_model else f"driver {args.driver}"
    rows = {f"training ({training_name}, augmented, epoch 0)": epoch_graphs(files, graph_recipe(args), 0),
            "inference (driven by the model)": inference_graphs(model=str(args.model)),
            "inference (driven by the heuristic)": inference_graphs(driver="heuristic")}
    statistics = {name: shortcut_statistics(graphs, scorer, args.node_threshold) for name, graphs in rows.items()}
    print(f"model {args.model}, {len(files)} sequences, node threshold {args.node_threshold}")
    print(TABLE_HEADER)
    for name, s in statistics.items():
        print(s.row(name))
    training, model_inference = list(statistics.values())[:2]
    with_edge = training.p_true_with_track_edge - model_inference.p_true_with_track_edge
    without_edge = training.p_true_without_track_edge - model_inference.p_true_without_track_edge
    recall = training.trackless_true_recall - model_inference.trackless_true_recall
    print(f"gap training - inference (model): P(true | track edge) {with_edge:+.3f}, "
          f"P(true | no track edge) {without_edge:+.3f}, trackless-true recall {recall:+.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
