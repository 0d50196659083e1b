#!/usr/bin/env python3
"""Runs the baseline trackers and ogr3mot on the same sequences, scores each with the official
devkit (+ HOTA/IDF1) and prints one table: rows = trackers, columns = AMOTA, AMOTP, MOTA, IDS,
FRAG, HOTA, IDF1 and tracking time per frame.

Example (KITTI val, after scripts/convert_kitti.py):
  scripts/benchmark_tracking.py --sequences data/kitti/sequences --scenes kitti_val \\
      --dataroot data/kitti/nuscenes --version v1.0-kitti --split kitti_val \\
      --config config/tracker_kitti.yaml --out eval/kitti_val"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from tqdm import tqdm

from ogr3mot_tools.baselines import BASELINES
from ogr3mot_tools.evaluation import COUNT_METRICS, evaluate_tracking, write_report
from ogr3mot_tools.results import result_box, write_results
from ogr3mot_tools.sequence import read_sequence
from ogr3mot_tools.workspace import workspace_binary

OGR3MOT_CLASSIFIERS = ("heuristic", "oracle", "nmp")
COLUMNS = ("amota", "amotp", "mota", "ids", "frag", "hota", "idf1")


def scene_files(folder: Path, scenes: list[str] | None, dataroot: Path, version: str,
                split: str) -> list[Path]:
    if scenes is None:
        splits = json.loads((dataroot / version / "splits.json").read_text())
        scenes = splits[split] if split in splits else None
    files = sorted(folder.glob("*.json"))
    if scenes is not None:
        files = [f for f in files if f.stem in set(scenes)]
    if not files:
        raise SystemExit(f"no sequence files for the split in {folder}")
    return files


def run_baseline(name: str, files: list[Path], out: Path) -> float:
    """Tracks every scene; returns the mean tracking time per frame (ms)."""
    samples, frames, seconds = [], 0, 0.0
    for path in tqdm(files, desc=name, leave=False):
        sequence = read_sequence(path)
        tracker = BASELINES[name]()
        for frame in sequence.frames:
            start = time.perf_counter()
            tracks = tracker.step(frame.timestamp, frame.detections)
            seconds += time.perf_counter() - start
            frames += 1
            samples.append((frame.sample_token, [
                result_box(frame.sample_token, f"{sequence.scene}_{t.track_id}", t.box, t.velocity,
                           t.object_class, t.score) for t in tracks]))
    write_results(out, samples)
    return 1000.0 * seconds / max(frames, 1)


def run_ogr3mot(binary: Path, config: Path, classifier: str, files: list[Path], out: Path,
                model: Path | None) -> float:
    timing = out.with_suffix(".timing.json")
    command = [str(binary), "--config", str(config), "--classifier", classifier, "--output", str(out),
               "--timing", str(timing), "--quiet", *map(str, files)]
    if classifier == "nmp":
        if model is None:
            raise SystemExit("ogr3mot-nmp needs --model")
        command += ["--model", str(model), "--device", "cpu"]
    subprocess.run(command, check=True, stderr=subprocess.DEVNULL)
    return json.loads(timing.read_text())["complete_ms_per_frame"]


def format_row(name: str, overall: dict, ms: float) -> str:
    cells = []
    for column in COLUMNS:
        value = overall.get(column)
        cells.append("n/a" if value is None else f"{value:.0f}" if column in COUNT_METRICS else f"{value:.3f}")
    return f"| {name} | " + " | ".join(cells) + f" | {ms:.3f} |"


def evaluate_one(args: tuple) -> tuple[str, dict]:
    name, results, dataroot, version, split, out = args
    metrics = evaluate_tracking(results, dataroot, version, split, out)
    write_report(metrics, out, name)
    return name, metrics


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sequences", type=Path, required=True, help="folder of sequence files")
    parser.add_argument("--scenes", default=None,
                        help="comma-separated scene names (default: the scenes of --split in splits.json)")
    parser.add_argument("--dataroot", type=Path, required=True, help="nuScenes-schema ground truth root")
    parser.add_argument("--version", required=True, help="table folder, e.g. v1.0-kitti")
    parser.add_argument("--split", required=True, help="split to evaluate")
    parser.add_argument("--config", type=Path, required=True, help="ogr3mot pipeline YAML")
    parser.add_argument("--binary", type=Path, default=None,
                        help="ogr3mot_track executable (default: from the test workspace)")
    parser.add_argument("--trackers", default="centerpoint,ab3dmot,simpletrack,ogr3mot-heuristic,ogr3mot-oracle",
                        help="comma-separated rows: baselines and ogr3mot-<classifier> (heuristic, oracle, nmp)")
    parser.add_argument("--model", type=Path, default=None, help="TorchScript model of the ogr3mot-nmp row")
    parser.add_argument("--jobs", type=int, default=2, help="evaluations run in parallel")
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    args = parser.parse_args()

    scenes = args.scenes.split(",") if args.scenes else None
    files = scene_files(args.sequences, scenes, args.dataroot, args.version, args.split)
    binary = args.binary or workspace_binary("ogr3mot_track")
    args.out.mkdir(parents=True, exist_ok=True)

    timings: dict[str, float] = {}
    jobs = []
    for name in args.trackers.split(","):
        results = args.out / f"{name}.results.json"
        if name in BASELINES:
            timings[name] = run_baseline(name, files, results)
        elif name.startswith("ogr3mot-") and name.split("-", 1)[1] in OGR3MOT_CLASSIFIERS:
            timings[name] = run_ogr3mot(binary, args.config, name.split("-", 1)[1], files, results, args.model)
        else:
            raise SystemExit(f"unknown tracker '{name}'")
        jobs.append((name, results, args.dataroot, args.version, args.split, args.out / name))

    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        metrics = dict(tqdm(pool.map(evaluate_one, jobs), total=len(jobs), desc="devkit evaluation"))

    header = "| tracker | " + " | ".join(c.upper() for c in COLUMNS) + " | ms/frame |"
    lines = [header, "|---" * (len(COLUMNS) + 2) + "|"]
    lines += [format_row(name, metrics[name]["overall"], timings[name]) for name, *_ in jobs]
    table = "\n".join(lines) + "\n"
    (args.out / "benchmark.md").write_text(table)
    (args.out / "benchmark.json").write_text(json.dumps(
        {name: {"overall": metrics[name]["overall"], "per_class": metrics[name]["per_class"],
                "ms_per_frame": timings[name]} for name, *_ in jobs}, indent=2))
    print(table, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
