"""The ablation runner (issue 7) on a tiny generated set: one row end to end (both stages trained,
tracked and scored by the devkit), a second row that reuses the first row's models, and the
cache: a repeated call trains and scores nothing again."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from conftest import REPO_ROOT, ogr3mot_binary


def run_ablation(data: Path, out: Path, row: str, stage: str = "two", extra: tuple = ()) -> str:
    env = {**os.environ, "OGR3MOT_WS": str(ogr3mot_binary().parents[3])}
    command = [sys.executable, str(REPO_ROOT / "scripts" / "run_ablation.py"), "--row", row, "--stage", stage,
               "--sequences", str(data / "sequences"), "--splits-file",
               str(data / "nuscenes" / "v1.0-synthetic" / "splits.json"), "--train-split", "synthetic_train",
               "--val-split", "synthetic_val", "--dataroot", str(data / "nuscenes"), "--version", "v1.0-synthetic",
               "--config", str(REPO_ROOT / "config" / "tracker_synthetic.yaml"), "--iterations", "1", "--epochs", "1",
               "--out", str(out), *extra]
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout


def generate(data: Path) -> None:
    subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "generate_synthetic.py"), "--out", str(data),
                    "--scenes", "3", "--val", "1", "--duration", "6", "--objects", "12", "--seed", "77"],
                   check=True, capture_output=True)


def test_one_row_end_to_end_then_a_reusing_row_and_the_cache(tmp_path) -> None:
    data = tmp_path / "data"
    generate(data)
    out = tmp_path / "ablation"
    first = run_ablation(data, out, "full")
    assert "full stage one: AMOTA" in first and "full stage two: AMOTA" in first
    stage_two = json.loads((out / "full" / "stage_two.json").read_text())
    assert stage_two["stage"] == 2 and stage_two["driver_model"].endswith("stage_one.pt")

    models = {p: p.stat().st_mtime for p in (out / "full").glob("stage_*.pt")}
    naive = run_ablation(data, out, "naive_matching")
    assert "train.py" not in naive  # the full row's models are reused
    assert {p: p.stat().st_mtime for p in (out / "full").glob("stage_*.pt")} == models
    assert (out / "naive_matching" / "eval_stage_two" / "benchmark.json").exists()

    again = run_ablation(data, out, "full")
    assert "train.py" not in again and "benchmark_tracking.py" not in again and "cached" in again
    printed = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "run_ablation.py"), "--table",
                              "--out", str(out)], capture_output=True, text=True, check=True).stdout
    assert "| full |" in printed and "| naive matching |" in printed and "not run" in printed


def test_a_recipe_and_tracking_rules_of_their_own(tmp_path) -> None:
    """Arguments after -- reach every row's training; --track-config tracks with other rules, which
    a matching row extends, while its training graphs keep the training config's."""
    data = tmp_path / "data"
    generate(data)
    rules = tmp_path / "rules.yaml"
    rules.write_text(f"extends: {REPO_ROOT / 'config' / 'tracker_synthetic.yaml'}\nupdater: {{node_threshold: 0.4}}\n")
    out = tmp_path / "ablation"
    recipe = ("--track-config", str(rules), "--", "--average-from", "0.5")
    printed = run_ablation(data, out, "no_track_nodes", "one", recipe)
    assert json.loads((out / "no_track_nodes" / "stage_one.json").read_text())["average_from"] == 0.5
    tracked = (out / "no_track_nodes" / "track_mpn.yaml").read_text()
    trained = (out / "no_track_nodes" / "train_mpn.yaml").read_text()
    assert str(rules) in tracked and "mpn" in tracked and "tracker_synthetic.yaml" in trained and "mpn" in trained
    assert f"--config {out / 'no_track_nodes' / 'track_mpn.yaml'}" in printed
    assert f"--config {out / 'no_track_nodes' / 'train_mpn.yaml'}" in printed
