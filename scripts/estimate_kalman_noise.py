#!/usr/bin/env python3
"""Estimates the per-class Kalman noise of the tracker from training sequences, as Chiu et al.
(2020) do: measurement noise from detections against their matched ground truth, process noise
from how ground-truth motion departs from constant velocity, initial covariance from the error of
a new track's first state. Writes the YAML that config/tracker*.yaml name in kalman_noise_file.

All variances; process noise per second of prediction (Var(residual) / dt), so the file serves
any frame rate. State order: x y z yaw length width height vx vy vz yaw_rate.

Example:
  scripts/estimate_kalman_noise.py data/kitti/sequences/{0000,0002,...}.json \\
      --out config/kalman_noise_kitti.yaml"""
from __future__ import annotations

import argparse
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from ogr3mot_tools.sequence import TRACKING_CLASSES, Box, read_sequence

DEFAULTS = Path(__file__).resolve().parents[1] / "config" / "kalman_noise_default.yaml"
MIN_SAMPLES = 20  # fewer samples than this keep the default of the class
PROCESS_FLOOR = 1e-4  # keeps every state correctable (ground-truth sizes never change)


def wrap(angle: np.ndarray | float) -> np.ndarray | float:
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


def heading_error(a: float, b: float) -> float:
    """Yaw difference with the pi ambiguity removed (the filter corrects flipped headings)."""
    d = float(wrap(a - b))
    return float(wrap(d + math.pi)) if abs(d) > math.pi / 2 else d


def box_vector(box: Box) -> np.ndarray:
    w, l, h = box.size
    return np.array([*box.translation, box.yaw, l, w, h])


class Statistics:
    """Residual samples of one class."""

    def __init__(self) -> None:
        self.measurement: list[np.ndarray] = []   # detection - truth, 7 box values
        self.velocity_measurement: list[np.ndarray] = []
        self.process: list[np.ndarray] = []        # residual / sqrt(dt), 11 states
        self.initial_velocity: list[np.ndarray] = []  # first velocity estimate - truth (vx, vy)

    @staticmethod
    def variance(samples: list[np.ndarray]) -> np.ndarray | None:
        if len(samples) < MIN_SAMPLES:
            return None
        return np.mean(np.square(np.array(samples)), axis=0)  # zero-mean residuals


def collect(paths: list[Path]) -> dict[str, Statistics]:
    stats: dict[str, Statistics] = defaultdict(Statistics)
    for path in tqdm(paths, desc="reading sequences"):
        sequence = read_sequence(path)
        truth_track: dict[str, list[tuple[float, Box, str]]] = defaultdict(list)
        detections_of: dict[str, list[tuple[float, object]]] = defaultdict(list)
        for frame in sequence.frames:
            truth = {g.instance: g for g in frame.ground_truth}
            for g in frame.ground_truth:
                truth_track[g.instance].append((frame.timestamp, g.box, g.object_class))
            for d in frame.detections:
                g = truth.get(d.gt_instance) if d.gt_instance else None
                if g is None:
                    continue
                residual = box_vector(d.box) - box_vector(g.box)
                residual[3] = heading_error(d.box.yaw, g.box.yaw)
                stats[g.object_class].measurement.append(residual)
                if d.velocity is not None and g.velocity is not None:
                    stats[g.object_class].velocity_measurement.append(np.subtract(d.velocity, g.velocity))
                detections_of[d.gt_instance].append((frame.timestamp, d))
        for instance, track in truth_track.items():
            _process_residuals(track, stats)
            _initial_velocity_errors(detections_of.get(instance, []), track, stats)
    return stats


def _states(track: list[tuple[float, Box, str]]) -> tuple[np.ndarray, np.ndarray]:
    """Ground-truth states (11) along a track; rates are forward differences (the velocity that
    carries the box to its next position), the last one repeated."""
    times = np.array([t for t, _, _ in track])
    boxes = np.array([box_vector(b) for _, b, _ in track])
    boxes[:, 3] = np.unwrap(boxes[:, 3])
    if len(track) > 1:
        rates = np.diff(boxes[:, :4], axis=0) / np.diff(times)[:, None]
        rates = np.vstack([rates, rates[-1:]])
    else:
        rates = np.zeros((1, 4))
    return times, np.hstack([boxes, rates])


def _process_residuals(track: list[tuple[float, Box, str]], stats: dict[str, Statistics]) -> None:
    if len(track) < 3:
        return
    object_class = track[0][2]
    times, states = _states(track)
    for k in range(len(track) - 1):
        dt = times[k + 1] - times[k]
        if dt <= 0:
            continue
        predicted = states[k].copy()
        predicted[0:3] += states[k, 7:10] * dt
        predicted[3] += states[k, 10] * dt
        residual = states[k + 1] - predicted
        residual[3] = float(wrap(residual[3]))
        stats[object_class].process.append(residual / math.sqrt(dt))


def _initial_velocity_errors(detections: list, track: list[tuple[float, Box, str]],
                             stats: dict[str, Statistics]) -> None:
    """A new track's velocity comes from its first two detections (or the detector's velocity)."""
    if len(detections) < 2 or len(track) < 2:
        return
    times, states = _states(track)
    truth_velocity = {float(t): states[k, 7:9] for k, t in enumerate(times)}
    (t0, d0), (t1, d1) = detections[0], detections[1]
    if t1 <= t0 or float(t1) not in truth_velocity:
        return
    if d1.velocity is not None:
        estimate = np.array(d1.velocity)
    else:
        estimate = (np.array(d1.box.translation[:2]) - np.array(d0.box.translation[:2])) / (t1 - t0)
    stats[track[0][2]].initial_velocity.append(estimate - truth_velocity[float(t1)])


def estimate(stats: dict[str, Statistics], defaults: dict, sources: list[str]) -> dict:
    classes = {}
    report = []
    for name in TRACKING_CLASSES:
        noise = {key: list(map(float, value)) for key, value in defaults["classes"][name].items()}
        s = stats.get(name)
        estimated = []
        if s is not None:
            box = Statistics.variance(s.measurement)
            if box is not None:
                noise["box_measurement"] = box.tolist()
                initial = np.array(noise["initial"])
                initial[:7] = box  # a new track starts at a detection
                noise["initial"] = initial.tolist()
                estimated.append(f"measurement ({len(s.measurement)})")
            velocity = Statistics.variance(s.velocity_measurement)
            if velocity is not None:
                noise["velocity_measurement"] = velocity.tolist()
                estimated.append(f"velocity measurement ({len(s.velocity_measurement)})")
            process = Statistics.variance(s.process)
            if process is not None:
                noise["process_per_second"] = np.maximum(process, PROCESS_FLOOR).tolist()
                estimated.append(f"process ({len(s.process)})")
            first_velocity = Statistics.variance(s.initial_velocity)
            if first_velocity is not None:
                initial = np.array(noise["initial"])
                initial[7:9] = first_velocity
                noise["initial"] = initial.tolist()
                estimated.append(f"initial velocity ({len(s.initial_velocity)})")
        report.append(f"  {name}: " + (", ".join(estimated) if estimated else "defaults (no data)"))
        classes[name] = {key: [round(v, 6) for v in value] for key, value in noise.items()}
    print("estimated from samples:\n" + "\n".join(report))
    return {"source": "scripts/estimate_kalman_noise.py on " + ", ".join(sources),
            "correct_yaw_flips": defaults.get("correct_yaw_flips", True),
            "measure_velocity": defaults.get("measure_velocity", True),
            "classes": classes}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sequences", nargs="+", type=Path, help="training sequence files with ground truth")
    parser.add_argument("--out", type=Path, required=True, help="Kalman noise YAML to write")
    parser.add_argument("--defaults", type=Path, default=DEFAULTS,
                        help="values kept for classes or terms without enough data")
    args = parser.parse_args()
    defaults = yaml.safe_load(args.defaults.read_text())
    result = estimate(collect(args.sequences), defaults, [p.stem for p in args.sequences])
    with open(args.out, "w") as f:
        f.write("# Per-class Kalman noise (variances) estimated from training data; see\n"
                "# config/kalman_noise_default.yaml for the layout.\n")
        yaml.safe_dump(result, f, sort_keys=False, default_flow_style=None, width=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
