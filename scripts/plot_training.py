#!/usr/bin/env python3
"""Plots training logs (training_log.csv of scripts/train.py): the mean loss per epoch and each
head's precision and recall, one line per run.

Example: scripts/plot_training.py --out docs/images/training_kitti.png \\
    stage1=/tmp/run/kitti-stage1-checkpoints/training_log.csv stage2=/tmp/run/kitti-checkpoints/training_log.csv"""
import argparse
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after choosing the headless backend)

HEADS = ("detection", "detection_edge", "track_edge")


def read_log(path: Path) -> dict:
    with path.open() as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("logs", nargs="+", help="NAME=training_log.csv (or a path: its folder name is used)")
    parser.add_argument("--out", type=Path, required=True, help="PNG to write")
    parser.add_argument("--title", default="NMP training", help="figure title")
    args = parser.parse_args()
    runs = []
    for item in args.logs:
        name, _, path = item.rpartition("=") if "=" in item else (Path(item).parent.name, "", item)
        runs.append((name, read_log(Path(path))))
    figure, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    for name, log in runs:
        if not log:
            continue
        epochs = log["epoch"]
        axes[0].plot(epochs, log["loss"], marker="o", label=name)
        for axis, head in zip(axes[1:], HEADS):
            line, = axis.plot(epochs, log[f"{head}_precision"], marker="o", label=f"{name} precision")
            axis.plot(epochs, log[f"{head}_recall"], marker="s", linestyle="--", color=line.get_color(),
                      label=f"{name} recall")
    axes[0].set_title("focal loss (mean per epoch)")
    for axis, head in zip(axes[1:], HEADS):
        axis.set_title(f"{head.replace('_', ' ')}: precision (-), recall (--)")
        axis.set_ylim(0.0, 1.02)
    for axis in axes:
        axis.set_xlabel("epoch")
        axis.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    figure.suptitle(args.title)
    figure.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
