#!/usr/bin/env python3
"""Exports a training checkpoint (final.pt of scripts/train.py) to TorchScript + JSON sidecar
with the torch of this machine: train where the GPU is, export where the deployment's libtorch
is, so the shipped file loads with that libtorch (Debian's 1.13 here). With --model instead, an
exported model is scripted again with today's network code: the same weights and digest, today's
forward (e.g. the fused inference layers).

Examples: scripts/export_model.py --checkpoint /tmp/run/kitti-checkpoints/final.pt --out models/kitti.pt
          scripts/export_model.py --model models/kitti.pt --out /tmp/kitti_rescripted.pt"""
import argparse
import sys
from pathlib import Path

from ogr3mot_tools.training import export, model_from_checkpoint, rescript


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--checkpoint", type=Path, help="checkpoint written by train.py")
    source.add_argument("--model", type=Path, help="an exported model (+ .json sidecar) to script again")
    parser.add_argument("--out", type=Path, required=True, help="TorchScript file to write (+ .json sidecar)")
    args = parser.parse_args()
    if args.model:
        model = rescript(args.model, args.out)
        print(f"wrote {args.out} (L = {model.iterations}, the weights of {args.model}, today's forward)")
        return 0
    model, config, log, sources = model_from_checkpoint(args.checkpoint)
    export(model, args.out, config, sources, log)
    print(f"wrote {args.out} (L = {model.iterations}, trained on {sources.get('config', '?')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
