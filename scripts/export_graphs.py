#!/usr/bin/env python3
"""Exports seeded, augmented training graphs (stage one) from the C++ core to shard files, one
per epoch (epoch-<e>.npz) and their provenance (meta.json), for scripts/train.py --shards on a machine without the core.

Example:
  scripts/export_graphs.py --sequences /tmp/kitti/sequences --split kitti_train \\
      --splits-file /tmp/kitti/nuscenes/v1.0-kitti/splits.json --config config/tracker_kitti.yaml \\
      --epochs 4 --out /tmp/kitti_shards"""
import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from ogr3mot_tools.graph_shards import save_shard
from ogr3mot_tools.training import add_graph_arguments, epoch_graphs, graph_recipe, graph_sources, training_files


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_graph_arguments(parser)
    parser.add_argument("--epochs", type=int, default=4, help="one shard per epoch (fresh augmentation each)")
    parser.add_argument("--out", type=Path, required=True, help="folder for epoch-<e>.npz")
    args = parser.parse_args()
    files = training_files(args.sequences, args.split, args.splits_file)
    recipe = graph_recipe(args)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "meta.json").write_text(json.dumps({**graph_sources(files, recipe), "shards": args.epochs}, indent=2))
    for epoch in tqdm(range(args.epochs), desc="exporting shards"):
        graphs = epoch_graphs(files, recipe, epoch)
        save_shard(graphs, args.out / f"epoch-{epoch}.npz")
    print(f"{args.epochs} shards of {len(files)} sequences -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
