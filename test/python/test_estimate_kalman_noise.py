"""scripts/estimate_kalman_noise.py recovers noise injected into synthetic data."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import yaml
from conftest import REPO_ROOT
from ogr3mot_tools.sequence import Box, Detection, Frame, GroundTruth, Sequence, write_sequence

DT = 0.5
MEASUREMENT_STD = np.array([0.3, 0.2, 0.1, 0.05, 0.25, 0.1, 0.08])  # x y z yaw l w h
VELOCITY_PROCESS_PER_SECOND = 0.8  # variance of the velocity change per second


def synthetic_sequence(seed: int) -> Sequence:
    rng = np.random.default_rng(seed)
    sequence = Sequence(f"noise-{seed}", "synthetic", detector_has_velocity=False)
    frames = [Frame(f"noise-{seed}-{k:04d}", k * DT) for k in range(40)]
    for n in range(30):
        position = rng.uniform(-50, 50, 2)
        velocity = rng.normal(0, 3, 2)
        size = np.array([1.9, 4.5, 1.6])
        yaw = rng.uniform(-3, 3)
        for frame in frames:
            truth = Box((float(position[0]), float(position[1]), 0.8), tuple(size), float(yaw))
            frame.ground_truth.append(GroundTruth(f"obj{n}", truth, "car"))
            noisy = np.array([*truth.translation, yaw, size[1], size[0], size[2]]) + rng.normal(0, MEASUREMENT_STD)
            frame.detections.append(Detection(
                Box(tuple(noisy[:3]), (float(noisy[5]), float(noisy[4]), float(noisy[6])), float(noisy[3])),
                "car", 0.9, None, f"obj{n}"))
            position = position + velocity * DT
            velocity = velocity + rng.normal(0, np.sqrt(VELOCITY_PROCESS_PER_SECOND * DT), 2)
    sequence.frames = frames
    return sequence


def test_recovers_injected_measurement_and_process_noise(tmp_path) -> None:
    paths = []
    for seed in range(2):
        paths.append(tmp_path / f"noise-{seed}.json")
        write_sequence(synthetic_sequence(seed), paths[-1])
    out = tmp_path / "noise.yaml"
    run = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "estimate_kalman_noise.py"),
                          *map(str, paths), "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    noise = yaml.safe_load(out.read_text())["classes"]
    car = noise["car"]
    assert car["box_measurement"] == pytest.approx((MEASUREMENT_STD ** 2).tolist(), rel=0.1)
    assert car["initial"][:7] == pytest.approx((MEASUREMENT_STD ** 2).tolist(), rel=0.1)
    assert car["process_per_second"][7] == pytest.approx(VELOCITY_PROCESS_PER_SECOND, rel=0.1)
    assert car["process_per_second"][8] == pytest.approx(VELOCITY_PROCESS_PER_SECOND, rel=0.1)
    assert car["process_per_second"][0] <= 1e-4  # positions move exactly with the velocity
    # Velocity from two noisy detections dt apart, against the velocity that carries the track on:
    # 2 Var(x) / dt^2 + q dt (60 tracks only, hence the wide tolerance).
    expected = 2 * 0.3 ** 2 / DT ** 2 + VELOCITY_PROCESS_PER_SECOND * DT
    assert car["initial"][7] == pytest.approx(expected, rel=0.25)
    # No bus in the data: the defaults stay.
    defaults = yaml.safe_load((REPO_ROOT / "config" / "kalman_noise_default.yaml").read_text())
    assert noise["bus"]["box_measurement"] == defaults["classes"]["bus"]["box_measurement"]


def test_written_file_loads_in_the_cpp_tracker(tmp_path) -> None:
    from conftest import ogr3mot_binary

    path = tmp_path / "noise-0.json"
    write_sequence(synthetic_sequence(0), path)
    noise = tmp_path / "noise.yaml"
    subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "estimate_kalman_noise.py"), str(path),
                    "--out", str(noise)], check=True, capture_output=True)
    config = tmp_path / "tracker.yaml"
    config.write_text(f"extends: {REPO_ROOT / 'config' / 'tracker_kitti.yaml'}\nkalman_noise_file: {noise}\n")
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--quiet", "--output",
                          str(tmp_path / "r.json"), str(path)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
