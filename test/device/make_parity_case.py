#!/usr/bin/env python3
"""Writes the case for nmp_parity_check: graphs of a shard and the scores the Python model gives
for them on the CPU and on CUDA, in one torch.save file that libtorch reads (torch::pickle_load).

Example: python3 test/device/make_parity_case.py --model kitti.pt --shard epoch-0.npz --out case.pt"""
import argparse
import sys
from pathlib import Path

import torch

from ogr3mot_tools.graph_shards import load_shard
from ogr3mot_tools.nmp import MODEL_INPUTS, graph_tensors


def scores(model: torch.jit.ScriptModule, inputs: list, device: str) -> list:
    with torch.no_grad():
        return [s.cpu() for s in model.to(device)(*[x.to(device) for x in inputs])]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, required=True)
    parser.add_argument("--shard", type=Path, required=True)
    parser.add_argument("--graphs", type=int, default=100)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--devices", default="cpu,cuda", help="devices whose Python scores are written")
    args = parser.parse_args()
    torch._C._jit_set_texpr_fuser_enabled(False)  # as the C++ TorchModel does
    model = torch.jit.load(str(args.model)).eval()
    graphs = [g for g in load_shard(args.shard) if len(g["detection_features"]) > 0][:args.graphs]
    case = {name: [] for name in MODEL_INPUTS}
    devices = args.devices.split(",")
    for device in devices:
        for head in ("detection", "detection_edge", "track_edge"):
            case[f"{device}/{head}"] = []
    for g in graphs:
        inputs = graph_tensors(g)
        for name, tensor in zip(MODEL_INPUTS, inputs):
            case[name].append(tensor.contiguous())
        for device in devices:
            for head, s in zip(("detection", "detection_edge", "track_edge"), scores(model, inputs, device)):
                case[f"{device}/{head}"].append(s)
    torch.save(case, str(args.out))
    print(f"{len(graphs)} graphs -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
