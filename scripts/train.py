#!/usr/bin/env python3
"""Trains the NMP network on graphs that the C++ core builds from sequence files, with the
paper's four augmentations redrawn every epoch, and exports it to TorchScript for the C++
classifier (ogr3mot_track --classifier nmp --model FILE, or the tracker nodelet).
Stage one ("offline"): tracks built from ground-truth associations through the Kalman filter.
Stage two (--driver-model, or both stages in one call with --two-stage): the stage-one model
drives the same C++ tracker over the training data and the model is retrained on the tracks it
made itself (Sec. 3.3).

Example (KITTI):
  scripts/train.py --sequences /tmp/kitti/sequences --split kitti_train \\
      --splits-file /tmp/kitti/nuscenes/v1.0-kitti/splits.json \\
      --config config/tracker_kitti.yaml --out models/kitti_stage1.pt
Needs the bindings (ogr3mot_py) of a built workspace on PYTHONPATH: source its devel/setup.bash."""
import argparse
import json
import sys
from pathlib import Path

from ogr3mot_tools.graph_shards import load_shard
from ogr3mot_tools.nmp import NmpNetwork
from ogr3mot_tools.training import (TrainingConfig, add_graph_arguments, epoch_graphs, export, graph_recipe,
                                    graph_sources, save_checkpoint, train, training_files)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_graph_arguments(parser)
    parser.add_argument("--shards", type=Path, default=None,
                        help="train on exported shards (epoch-<e>.npz + meta.json, scripts/export_graphs.py) "
                             "instead of making graphs: for machines without the C++ core")
    parser.add_argument("--out", type=Path, required=True, help="TorchScript file to write (+ .json sidecar)")
    parser.add_argument("--iterations", type=int, default=4, help="NMP iterations L (0 = no message passing)")
    parser.add_argument("--epochs", type=int, default=4, help="epochs (paper: 4)")
    parser.add_argument("--batch-size", type=int, default=16, help="graphs per batch (paper: 16)")
    parser.add_argument("--learning-rate", type=float, default=5e-4, help="Adam learning rate (paper: 5e-4)")
    parser.add_argument("--weight-decay", type=float, default=0.01, help="weight decay (paper: 0.01)")
    parser.add_argument("--coupled-weight-decay", action="store_true",
                        help="ablation: Adam's L2-in-the-gradient decay instead of decoupled decay (AdamW)")
    parser.add_argument("--lr-schedule", choices=("constant", "cosine"), default="constant",
                        help="constant (paper) or cosine decay to 0 over the run")
    parser.add_argument("--average-from", type=float, default=1.0,
                        help="average the weights after every step from this fraction of the run on and "
                             "export the average (SWA; e.g. 0.5 = the second half; 1 = off)")
    parser.add_argument("--class-balance-power", type=float, default=0.0,
                        help="per-class loss weights (mean count / class count) ** P (0 = off, 0.5 = "
                             "square root of the inverse frequency)")
    parser.add_argument("--prior-balance-power", type=float, default=0.0,
                        help="per head and class, weight positives and negatives so that every class has the "
                             "head's pooled positive rate (1), part of the way (0 < P < 1) or not at all (0)")
    parser.add_argument("--node-self-input", action="store_true",
                        help="node updates also see the node's previous and initial embeddings (not in Eq. 5)")
    parser.add_argument("--no-focal-loss", action="store_true", help="plain binary cross-entropy")
    parser.add_argument("--no-node-features", action="store_true", help="ablation: node inputs zeroed")
    parser.add_argument("--no-edge-features", action="store_true", help="ablation: edge inputs zeroed")
    parser.add_argument("--device", default="cpu", help="torch device for training (cpu, cuda)")
    parser.add_argument("--checkpoints", type=Path, default=None,
                        help="folder for the per-epoch checkpoint and training_log.csv; a run that finds a "
                             "checkpoint there resumes (default: <out>-checkpoints next to --out)")
    parser.add_argument("--two-stage", action="store_true",
                        help="train stage one (<out>-stage1.pt), then stage two on the tracks it makes; "
                             "<out> is the stage-two model")
    parser.add_argument("--no-export", action="store_true",
                        help="write only the final checkpoint (final.pt), to export with "
                             "scripts/export_model.py where the deployment's torch runs")
    args = parser.parse_args()
    if not 0.0 <= args.average_from <= 1.0:
        parser.error(f"--average-from must be in [0, 1], got {args.average_from}")
    if args.two_stage:
        if args.shards or args.driver_model or args.no_export:
            parser.error("--two-stage makes its own graphs and exports both models")
        stage_one = args.out.with_name(args.out.stem + "-stage1.pt")
        run_stage(args, stage_one)
        args.driver_model = stage_one
    run_stage(args, args.out)
    return 0


def run_stage(args: argparse.Namespace, out: Path) -> None:
    import torch

    if args.shards:
        shard_files = sorted(args.shards.glob("epoch-*.npz"))
        sources = json.loads((args.shards / "meta.json").read_text())

        def graphs_of_epoch(epoch: int) -> list:
            return load_shard(shard_files[epoch % len(shard_files)])
    else:
        files = training_files(args.sequences, args.split, args.splits_file)
        recipe = graph_recipe(args)
        sources = graph_sources(files, recipe)

        def graphs_of_epoch(epoch: int) -> list:
            return epoch_graphs(files, recipe, epoch)

    config = TrainingConfig(iterations=args.iterations, epochs=args.epochs, batch_size=args.batch_size,
                            learning_rate=args.learning_rate, weight_decay=args.weight_decay,
                            decoupled_weight_decay=not args.coupled_weight_decay,
                            lr_schedule=args.lr_schedule, class_balance_power=args.class_balance_power,
                            prior_balance_power=args.prior_balance_power,
                            use_focal_loss=not args.no_focal_loss, average_from=args.average_from,
                            seed=args.seed)
    torch.manual_seed(args.seed)
    model = NmpNetwork(iterations=args.iterations, use_velocity=sources["use_velocity"],
                       use_node_features=not args.no_node_features, use_edge_features=not args.no_edge_features,
                       node_self_input=args.node_self_input,
                       velocity_optional=sources.get("velocity_optional", False))
    checkpoints = args.checkpoints or out.with_name(out.stem + "-checkpoints")
    if args.two_stage:
        checkpoints = out.with_name(out.stem + "-checkpoints")
    model, log = train(model, graphs_of_epoch, config, args.device, checkpoints, sources)
    save_checkpoint(checkpoints / "final.pt", model, None, config, log, sources)
    if not args.no_export:
        export(model, out, config, sources, log)
        print(f"wrote {out} (stage {sources.get('stage', 1)})")
    print(f"final checkpoint {checkpoints / 'final.pt'}, log {checkpoints / 'training_log.csv'}")


if __name__ == "__main__":
    sys.exit(main())
