#!/usr/bin/env python3
"""Per-stage tracking time per frame, measured the way the paper's runtime table (Suppl. A.4,
Table 4) splits it: graph generation, NMP + classification, post-processing (track update) and
the complete step. Runs ogr3mot_track on one core (--jobs 1) over given sequence files, or over
a generated nuScenes-scale set (--generate: at least 200 detections per frame).

Example:
  scripts/benchmark_runtime.py --generate
  scripts/benchmark_runtime.py --sequences data/kitti/sequences/00{01,06,08}.json \\
      --config config/tracker_kitti.yaml"""
from __future__ import annotations

import argparse
import json
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from ogr3mot_tools.sequence import read_sequence, write_sequence
from ogr3mot_tools.synthetic import DetectorModel, SceneConfig, generate_scene
from ogr3mot_tools.workspace import workspace_binary

REPO = Path(__file__).resolve().parents[1]


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sequences", type=Path, nargs="*", default=[], help="sequence files to track")
    parser.add_argument("--generate", action="store_true", help="track a generated dense set instead")
    parser.add_argument("--objects", type=int, default=650, help="objects per generated scene")
    parser.add_argument("--false-positives", type=float, default=100.0,
                        help="low-score false positives per generated frame (raw detector output has many)")
    parser.add_argument("--scenes", type=int, default=3, help="generated scenes (40 frames at 2 Hz each)")
    parser.add_argument("--config", type=Path, default=REPO / "config" / "tracker.yaml")
    parser.add_argument("--classifier", default="heuristic", help="heuristic | oracle | nmp")
    parser.add_argument("--model", type=Path, default=None, help="TorchScript model for nmp")
    parser.add_argument("--device", default="cpu", help="cpu | cuda for nmp")
    parser.add_argument("--binary", type=Path, default=None, help="ogr3mot_track (default: test workspace)")
    parser.add_argument("--repeat", type=int, default=5,
                        help="runs over the same data; the table shows each stage's median")
    parser.add_argument("--json", type=Path, default=None, help="also write the numbers as JSON")
    parser.add_argument("--results", type=Path, default=None,
                        help="also keep the last run's tracking results (nuScenes JSON)")
    args = parser.parse_args()
    binary = args.binary or workspace_binary("ogr3mot_track")

    with tempfile.TemporaryDirectory() as tmp:
        files = list(args.sequences)
        if args.generate:
            for i in range(args.scenes):
                path = Path(tmp) / f"dense-{i}.json"
                config = SceneConfig(objects=args.objects,
                                     detector=DetectorModel(false_positives_per_frame=args.false_positives))
                write_sequence(generate_scene(f"dense-{i}", 1000 + i, config), path)
                files.append(path)
        if not files:
            parser.error("give --sequences or --generate")
        frames = detections = 0
        for path in files:
            sequence = read_sequence(path)
            frames += len(sequence.frames)
            detections += sum(len(f.detections) for f in sequence.frames)
        timing_path = Path(tmp) / "timing.json"
        runs = []
        model = ["--model", str(args.model), "--device", args.device] if args.classifier == "nmp" else []
        if args.classifier == "nmp" and args.model is None:
            parser.error("--classifier nmp needs --model")
        for _ in range(args.repeat):
            subprocess.run([str(binary), "--config", str(args.config), "--classifier", args.classifier, *model,
                            "--jobs", "1", "--quiet", "--output", str(Path(tmp) / "results.json"),
                            "--timing", str(timing_path), *map(str, files)], check=True, stderr=subprocess.DEVNULL)
            runs.append(json.loads(timing_path.read_text()))
        if args.results:
            shutil.copyfile(Path(tmp) / "results.json", args.results)
        timing = {key: statistics.median(run[key] for run in runs) for key in runs[0]}

    where = f", NMP on {args.device}" if args.classifier == "nmp" else ""
    rows = [("Complete", "complete"), (f"classification ({args.classifier})", "classify"),
            ("Graph generation", "graph_build"), ("Post-processing", "update")]
    print(f"{len(files)} scenes, {frames} frames, {detections / frames:.1f} detections per frame, "
          f"one core of {cpu_name()}{where}, median of {args.repeat} runs")
    print(f"graph per frame: {timing['detection_nodes_per_frame']:.0f} detection nodes, "
          f"{timing['track_nodes_per_frame']:.0f} track nodes, {timing['detection_edges_per_frame']:.0f} detection "
          f"edges, {timing['track_edges_per_frame']:.0f} track edges")
    print("| module | latency (ms) | p50 (ms) | p99 (ms) | fps |\n|---|---|---|---|---|")
    for name, key in rows:
        ms = timing[f"{key}_ms_per_frame"]
        fps = f"{1000.0 / ms:.0f}" if ms > 0 else "-"
        print(f"| {name} | {ms:.3f} | {timing[f'{key}_ms_p50']:.3f} | {timing[f'{key}_ms_p99']:.3f} | {fps} |")
    both = timing["graph_build_ms_per_frame"] + timing["update_ms_per_frame"]
    print(f"| Graph generation + post-processing | {both:.3f} | | | {1000.0 / both:.0f} |")
    if args.json:
        args.json.write_text(json.dumps({"frames": frames, "detections_per_frame": detections / frames,
                                         "cpu": cpu_name(), "device": args.device, **timing}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
