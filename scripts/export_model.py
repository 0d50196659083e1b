#!/usr/bin/env python3
"""Exports a training checkpoint (final.pt of scripts/train.py) to TorchScript + JSON sidecar
with the torch of this machine: train where the GPU is, export where the deployment's libtorch
is, so the shipped file loads with that libtorch (Debian's 1.13 here).

Example: scripts/export_model.py --checkpoint /tmp/run/kitti-checkpoints/final.pt --out models/kitti.pt"""
import argparse
import sys
from pathlib import Path

from ogr3mot_tools.training import export, model_from_checkpoint


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path, required=True, help="checkpoint written by train.py")
    parser.add_argument("--out", type=Path, required=True, help="TorchScript file to write (+ .json sidecar)")
    args = parser.parse_args()
    model, config, log, sources = model_from_checkpoint(args.checkpoint)
    export(model, args.out, config, sources, log)
    print(f"wrote {args.out} (L = {model.iterations}, trained on {sources.get('config', '?')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
