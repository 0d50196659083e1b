#!/usr/bin/env python3
"""NMP + classification time per frame (the paper's Table 4 row) for an exported model on the
graphs of a shard, on the CPU or a GPU: one forward per graph with the host sync that returns the
scores, after a warm-up; prints median and mean per graph, the graph sizes, and the number of
kernel-launching ops of one forward (torch profiler; on a GPU a forward's time is mostly its
kernel count).

Example: scripts/benchmark_nmp.py --model models/kitti.pt --shard /tmp/shards/epoch-0.npz --device cuda"""
import argparse
import collections
import statistics
import sys
import time
from pathlib import Path

import torch

from ogr3mot_tools.graph_shards import load_shard
from ogr3mot_tools.nmp import graph_tensors


# aten ops that launch a kernel of their own (views such as t or squeeze do not)
KERNEL_OPS = {"aten::addmm", "aten::_addmm_activation", "aten::mm", "aten::relu", "aten::cat", "aten::index",
              "aten::index_add_", "aten::zeros", "aten::add", "aten::sub", "aten::mul", "aten::div", "aten::sigmoid"}


def kernel_ops(model: torch.jit.ScriptModule, inputs: list) -> collections.Counter:
    """Kernel-launching ops of one forward, outermost only (an op inside another is its kernel)."""
    with torch.no_grad(), torch.profiler.profile(activities=[torch.profiler.ProfilerActivity.CPU]) as profile:
        model(*inputs)
    return collections.Counter(e.name for e in profile.events() if e.name in KERNEL_OPS
                               and (e.cpu_parent is None or e.cpu_parent.name not in KERNEL_OPS))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, required=True, help="TorchScript model")
    parser.add_argument("--shard", type=Path, required=True, help="graph shard (.npz)")
    parser.add_argument("--device", default="cpu", help="cpu or cuda")
    parser.add_argument("--graphs", type=int, default=500, help="graphs timed (after 20 warm-up runs)")
    parser.add_argument("--jit-fusion", action="store_true",
                        help="keep TorchScript's GPU kernel fusion on (off by default: with graphs of "
                             "changing size it recompiles, and torch 2.11 failed on it with a dtype error)")
    args = parser.parse_args()
    if not args.jit_fusion:
        torch._C._jit_set_texpr_fuser_enabled(False)
        torch._C._jit_override_can_fuse_on_gpu(False)
    model = torch.jit.load(str(args.model), map_location=args.device).eval()
    graphs = [g for g in load_shard(args.shard) if len(g["detection_features"]) > 0][:args.graphs]
    inputs = [[x.to(args.device) for x in graph_tensors(g)] for g in graphs]
    times = []
    with torch.no_grad():
        for k in range(20):
            model(*inputs[k % len(inputs)])
        for x in inputs:
            start = time.perf_counter()
            scores = model(*x)
            _ = [s.cpu() for s in scores]  # the one sync that returns the scores
            times.append(1000.0 * (time.perf_counter() - start))
    sizes = [(len(g["detection_features"]), len(g["detection_edge_source"]), len(g["track_edge_detection"]))
             for g in graphs]
    mean_sizes = [statistics.mean(s[i] for s in sizes) for i in range(3)]
    name = torch.cuda.get_device_name(0) if args.device.startswith("cuda") else "cpu"
    print(f"{args.model.name} on {name}: {len(times)} graphs, mean {mean_sizes[0]:.0f} detection nodes, "
          f"{mean_sizes[1]:.0f} detection edges, {mean_sizes[2]:.0f} track edges")
    print(f"NMP + classification: median {statistics.median(times):.3f} ms, mean {statistics.mean(times):.3f} ms")
    ops = kernel_ops(model, inputs[0])
    print(f"kernel-launching ops per forward (first graph): {sum(ops.values())} ({dict(sorted(ops.items()))})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
