#!/usr/bin/env python3
"""Makes one model from several exported NMP models trained for the same tracker settings (e.g.
the same recipe with other seeds): its scores are the mean of the members' probabilities, which
evens out the seed-to-seed spread of single models. The members run stacked, in one pass over
the network (one batched matrix product per layer).

Example: scripts/make_ensemble.py --out /tmp/kitti_ens.pt /tmp/runs/kitti_s{0,1,2,3,4}.pt"""
import argparse
import sys
from pathlib import Path

from ogr3mot_tools.ensemble import write_ensemble


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("members", type=Path, nargs="+", help="exported models (scripts/train.py --out)")
    parser.add_argument("--out", type=Path, required=True, help="TorchScript file to write (+ .json sidecar)")
    args = parser.parse_args()
    try:
        write_ensemble(args.members, args.out)
    except ValueError as error:
        raise SystemExit(f"make_ensemble: {error}") from error
    print(f"wrote {args.out} ({len(args.members)} members)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
