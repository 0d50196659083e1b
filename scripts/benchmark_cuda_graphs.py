#!/usr/bin/env python3
"""Would CUDA graphs pay for the NMP classifier? Times an exported model on the graphs of a shard
two ways on one GPU, each with the host copies a tracker needs (inputs in, scores out): eager
(one forward per graph), and replay of a CUDA graph captured per size bucket
(ogr3mot_tools/padding.py: padded inputs copied from pinned host buffers, forward, scores copied
back, all inside the graph; one memory pool for all graphs). Prints median and p99 per graph,
the capture cost, the largest score difference against eager, and GPU memory. --precision tf32
or bf16 runs both paths in that precision and also gives the largest difference against fp32
eager (the C++ classifier runs fp32 with TF32 off).

Example (on the GPU machine): scripts/benchmark_cuda_graphs.py --model models/kitti.pt --shard kitti/epoch-0.npz"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import torch

from ogr3mot_tools.graph_shards import load_shard
from ogr3mot_tools.nmp import graph_tensors
from ogr3mot_tools.padding import buckets_for, padded, real_rows


class CapturedBucket:
    """One CUDA graph: pinned host inputs -> device -> forward -> pinned host scores."""

    def __init__(self, model: torch.jit.ScriptModule, example: list, pool) -> None:
        self.host_in = [x.pin_memory() for x in example]
        device_in = [x.cuda() for x in example]
        side = torch.cuda.Stream()
        side.wait_stream(torch.cuda.current_stream())
        with torch.cuda.stream(side), torch.no_grad():
            for _ in range(3):  # warm-up (TorchScript's first runs optimise the graph) off the capture
                scores = model(*device_in)
        torch.cuda.current_stream().wait_stream(side)
        # Host buffers before the capture: pinned allocation is not a stream operation.
        self.host_out = [torch.empty(s.shape, dtype=s.dtype, pin_memory=True) for s in scores]
        self.graph = torch.cuda.CUDAGraph()
        with torch.cuda.graph(self.graph, pool=pool), torch.no_grad():
            for target, source in zip(device_in, self.host_in):
                target.copy_(source, non_blocking=True)
            scores = model(*device_in)
            for target, source in zip(self.host_out, scores):
                target.copy_(source, non_blocking=True)

    def run(self, inputs: list) -> list:
        for target, source in zip(self.host_in, inputs):
            target.copy_(source)
        self.graph.replay()
        torch.cuda.current_stream().synchronize()
        return self.host_out


def percentile(values: list, q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, required=True, help="TorchScript model")
    parser.add_argument("--shard", type=Path, required=True, help="graph shard (.npz)")
    parser.add_argument("--graphs", type=int, default=500, help="graphs timed")
    parser.add_argument("--precision", choices=["fp32", "tf32", "bf16"], default="fp32")
    args = parser.parse_args()
    torch._C._jit_set_texpr_fuser_enabled(False)  # as scripts/benchmark_nmp.py: shapes vary per graph
    torch._C._jit_override_can_fuse_on_gpu(False)
    torch.backends.cuda.matmul.allow_tf32 = False  # fp32, as the C++ classifier
    model = torch.jit.load(str(args.model), map_location="cuda").eval()
    graphs = [graph_tensors(g) for g in load_shard(args.shard) if len(g["detection_features"]) > 0][:args.graphs]
    with torch.no_grad():
        fp32_scores = [[s.cpu() for s in model(*[t.cuda() for t in x])] for x in graphs]
    if args.precision == "tf32":
        torch.backends.cuda.matmul.allow_tf32 = True
    elif args.precision == "bf16":
        model = model.to(torch.bfloat16)
        graphs = [[t.to(torch.bfloat16) if t.is_floating_point() else t for t in x] for x in graphs]

    eager_ms, eager_scores = [], []
    with torch.no_grad():
        for x in graphs[:20]:
            model(*[t.cuda() for t in x])
        for x in graphs:
            start = time.perf_counter()
            scores = [s.float().cpu() for s in model(*[t.cuda() for t in x])]
            eager_ms.append(1000.0 * (time.perf_counter() - start))
            eager_scores.append(scores)

    pool, captured, capture_s, worst, worst_fp32 = torch.cuda.graph_pool_handle(), {}, 0.0, 0.0, 0.0
    for x, reference, fp32 in zip(graphs, eager_scores, fp32_scores):  # capture every bucket, check
        key = buckets_for(x)
        grown = padded(x, key)
        if key not in captured:
            start = time.perf_counter()
            captured[key] = CapturedBucket(model, grown, pool)
            capture_s += time.perf_counter() - start
        for a, b, c in zip(real_rows(captured[key].run(grown), x), reference, fp32):
            if a.numel():
                worst = max(worst, float((a.float() - b).abs().max()))
                worst_fp32 = max(worst_fp32, float((a.float() - c).abs().max()))
    graph_ms = []
    for x in graphs:  # the steady state: every bucket captured
        key = buckets_for(x)
        grown = padded(x, key)
        start = time.perf_counter()
        real_rows(captured[key].run(grown), x)
        graph_ms.append(1000.0 * (time.perf_counter() - start))

    sizes = [statistics.mean(x[k].size(0) for x in graphs) for k in (0, 1, 2, 3)]
    print(f"{args.model.name} on {torch.cuda.get_device_name(0)} (torch {torch.__version__}): {len(graphs)} graphs, "
          f"mean {sizes[0]:.0f} detections, {sizes[1]:.0f} track nodes, {sizes[2]:.0f} detection edges, "
          f"{sizes[3]:.0f} track edges, {args.precision}")
    print("| path | p50 ms | p99 ms |\n|---|---|---|")
    print(f"| eager (copies in and out) | {statistics.median(eager_ms):.3f} | {percentile(eager_ms, 0.99):.3f} |")
    print(f"| CUDA graph replay (padding on the host included) | {statistics.median(graph_ms):.3f} | "
          f"{percentile(graph_ms, 0.99):.3f} |")
    print(f"{len(captured)} buckets captured in {capture_s:.2f} s; max |graph - eager| = {worst:.2e}, "
          f"max |graph - fp32 eager| = {worst_fp32:.2e}; "
          f"GPU memory allocated {torch.cuda.memory_allocated() / 2**20:.0f} MiB, "
          f"reserved {torch.cuda.memory_reserved() / 2**20:.0f} MiB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
