"""nuScenes-schema dataroot + detection JSON -> converter -> trackers -> evaluate.py, end to end
on a small generated set (the paper's setting: 2 Hz, 7 classes, world frame, velocities)."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import REPO_ROOT, ogr3mot_binary
from ogr3mot_tools.sequence import read_sequence

SCRIPTS = REPO_ROOT / "scripts"


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("synthetic")
    subprocess.run([sys.executable, str(SCRIPTS / "generate_synthetic.py"), "--out", str(out), "--scenes", "3",
                    "--val", "2", "--duration", "10", "--objects", "25"], check=True, capture_output=True)
    return out


def test_converter_reads_the_dataroot_through_the_devkit(generated, tmp_path) -> None:
    out = tmp_path / "converted"
    run = subprocess.run([sys.executable, str(SCRIPTS / "convert_nuscenes.py"), "--dataroot",
                          str(generated / "nuscenes"), "--version", "v1.0-synthetic", "--split", "synthetic_val",
                          "--detections", str(generated / "detections.json"), "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    converted = sorted(out.glob("*.json"))
    assert [p.stem for p in converted] == ["synth-0001", "synth-0002"]
    original = read_sequence(generated / "sequences" / "synth-0001.json")
    sequence = read_sequence(converted[0])
    assert sequence.detector_has_velocity
    assert len(sequence.frames) == len(original.frames) == 20
    frame, source = sequence.frames[5], original.frames[5]
    assert frame.sample_token == source.sample_token
    assert frame.timestamp == pytest.approx(source.timestamp)
    assert frame.ego_translation == pytest.approx(source.ego_translation)
    assert {g.instance for g in frame.ground_truth} == {g.instance for g in source.ground_truth}
    assert 0 < len(frame.detections) <= len(source.detections)  # class ranges drop far detections
    matched = [d for d in frame.detections if d.gt_instance is not None]
    assert len(matched) >= 0.5 * len(frame.detections)


def test_pipeline_from_dataroot_to_devkit_scores(generated, tmp_path) -> None:
    sequences = tmp_path / "sequences"
    subprocess.run([sys.executable, str(SCRIPTS / "convert_nuscenes.py"), "--dataroot", str(generated / "nuscenes"),
                    "--version", "v1.0-synthetic", "--split", "synthetic_val", "--detections",
                    str(generated / "detections.json"), "--out", str(sequences)], check=True, capture_output=True)
    out = tmp_path / "bench"
    run = subprocess.run([sys.executable, str(SCRIPTS / "benchmark_tracking.py"), "--sequences", str(sequences),
                          "--dataroot", str(generated / "nuscenes"), "--version", "v1.0-synthetic",
                          "--split", "synthetic_val", "--config", str(REPO_ROOT / "config" / "tracker.yaml"),
                          "--binary", str(ogr3mot_binary()), "--trackers",
                          "centerpoint,ab3dmot,simpletrack,ogr3mot-heuristic,ogr3mot-oracle", "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    table = json.loads((out / "benchmark.json").read_text())
    assert set(table) == {"centerpoint", "ab3dmot", "simpletrack", "ogr3mot-heuristic", "ogr3mot-oracle"}
    for name, row in table.items():
        assert row["overall"]["amota"] is not None, name
        assert row["ms_per_frame"] > 0, name
    # The oracle associates perfectly: no tracker keeps identities better. (Its AMOTA can trail a
    # baseline: the paper's two-step initialisation never reports a track's first detection.)
    others = [row["overall"] for name, row in table.items() if name != "ogr3mot-oracle"]
    oracle = table["ogr3mot-oracle"]["overall"]
    assert oracle["idf1"] >= max(o["idf1"] for o in others)
    assert oracle["ids"] <= min(o["ids"] for o in others)
    assert "| ogr3mot-oracle |" in run.stdout
