"""KITTI tracking -> sequences + nuScenes-schema ground truth, on a generated KITTI-like root."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO_ROOT, ogr3mot_binary, yaw_close
from ogr3mot_tools.evaluation import evaluate_tracking
from ogr3mot_tools.kitti import (KittiFormatError, camera_box_to_z_up, convert_sequence, score_to_unit)
from ogr3mot_tools.sequence import read_sequence

NUM_FRAMES = 30


def make_kitti_root(root: Path) -> Path:
    """Sequence 0000: a car driving away (track 3), a pedestrian (track 5), a Van and DontCare
    rows; PointRCNN rows near both objects plus one car false positive."""
    (root / "label_02").mkdir(parents=True)
    labels, cars, pedestrians = [], [], []
    for f in range(NUM_FRAMES):
        z_car = 10.0 + 0.8 * f  # 8 m/s forward at 10 Hz
        labels.append(f"{f} 3 Car 0 0 -1.5 100 100 200 200 1.5 1.8 4.2 2.0 1.6 {z_car:.3f} -1.5708")
        labels.append(f"{f} 5 Pedestrian 0 0 0.1 300 100 320 200 1.7 0.6 0.8 -3.0 1.7 15.0 0.0")
        labels.append(f"{f} 7 Van 0 0 0 0 0 10 10 2.0 2.0 5.0 8.0 1.6 30.0 0.0")
        labels.append(f"{f} -1 DontCare -1 -1 -10 0 0 10 10 -1 -1 -1 -1000 -1000 -1000 -10")
        cars.append(f"{f},2,100,100,200,200,{8.0 + 0.1 * f:.2f},1.5,1.8,4.2,2.1,1.6,{z_car + 0.2:.3f},-1.5708,-1.5")
        cars.append(f"{f},2,0,0,10,10,-0.5,1.5,1.8,4.2,-12.0,1.6,40.0,0.0,0.0")
        pedestrians.append(f"{f},1,300,100,320,200,3.0,1.7,0.6,0.8,-3.1,1.7,15.1,0.0,0.1")
    (root / "label_02" / "0000.txt").write_text("\n".join(labels) + "\n")
    for kind, rows in (("Car", cars), ("Pedestrian", pedestrians), ("Cyclist", [])):
        folder = root / "pointrcnn_det" / f"pointrcnn_{kind}_val"
        folder.mkdir(parents=True)
        (folder / "0000.txt").write_text("\n".join(rows) + ("\n" if rows else ""))
    return root


def test_camera_boxes_become_z_up_boxes() -> None:
    box = camera_box_to_z_up(h=1.5, w=1.8, l=4.2, x=1.0, y=1.6, z=20.0, rotation_y=0.0)
    assert box.translation == pytest.approx((20.0, -1.0, -0.85))
    assert box.size == (1.8, 4.2, 1.5)  # (width, length, height)
    assert yaw_close(box.yaw, -math.pi / 2)  # ry = 0 faces camera-x (right) = -y in z-up
    assert yaw_close(camera_box_to_z_up(1, 1, 1, 0, 0, 5, -math.pi / 2).yaw, 0.0)  # forward


def test_scores_map_monotonically_into_the_unit_interval() -> None:
    raw = [-0.85, 0.0, 2.0, 15.6]
    mapped = [score_to_unit(s) for s in raw]
    assert all(0.0 < m < 1.0 for m in mapped)
    assert mapped == sorted(mapped) and len(set(mapped)) == len(mapped)


def test_converted_sequence(tmp_path) -> None:
    sequence = convert_sequence(make_kitti_root(tmp_path), "0000")
    assert sequence.detector == "pointrcnn" and not sequence.detector_has_velocity
    assert len(sequence.frames) == NUM_FRAMES
    first = sequence.frames[0]
    assert first.sample_token == "kitti-0000-000000"
    assert sequence.frames[7].timestamp == pytest.approx(0.7)
    assert {g.object_class for g in first.ground_truth} == {"car", "pedestrian"}  # Van, DontCare dropped
    by_instance = {g.instance: g for g in first.ground_truth}
    assert set(by_instance) == {"kitti-0000-3", "kitti-0000-5"}
    assert by_instance["kitti-0000-3"].velocity == pytest.approx((8.0, 0.0))
    matched = {d.gt_instance for d in first.detections}
    assert matched == {"kitti-0000-3", "kitti-0000-5", None}  # the far false positive stays unmatched
    assert all(d.velocity is None for d in first.detections)


def test_testing_sequences_take_no_training_labels(tmp_path) -> None:
    # label_02/0000.txt is training sequence 0000; testing sequence 0000 is another drive.
    root = make_kitti_root(tmp_path)
    for kind in ("Car", "Pedestrian", "Cyclist"):
        (root / "pointrcnn_det" / f"pointrcnn_{kind}_val").rename(root / "pointrcnn_det" / f"pointrcnn_{kind}_test")
    sequence = convert_sequence(root, "0000", "test")
    assert sum(len(f.detections) for f in sequence.frames) == 3 * NUM_FRAMES  # two cars, one pedestrian
    assert all(not f.ground_truth and all(d.gt_instance is None for d in f.detections) for f in sequence.frames)


def test_matching_is_class_aware(tmp_path) -> None:
    root = make_kitti_root(tmp_path)
    path = root / "pointrcnn_det" / "pointrcnn_Cyclist_val" / "0000.txt"
    path.write_text("0,3,0,0,1,1,5.0,1.7,0.6,1.8,2.0,1.6,10.0,-1.5708,0\n")  # a cyclist on the car
    frame = convert_sequence(root, "0000").frames[0]
    cyclist = next(d for d in frame.detections if d.object_class == "bicycle")
    assert cyclist.gt_instance is None


def test_bad_rows_name_the_file_and_line(tmp_path) -> None:
    root = make_kitti_root(tmp_path)
    path = root / "label_02" / "0000.txt"
    path.write_text(path.read_text() + "30 3 Car 0 0 0 1 1 2 2 1.5 nan 4.2 2.0 1.6 10.0 0.0\n")
    with pytest.raises(KittiFormatError, match=f"{path}:{4 * NUM_FRAMES + 1}"):
        convert_sequence(root, "0000")


def test_convert_track_and_score_end_to_end(tmp_path) -> None:
    root = make_kitti_root(tmp_path / "kitti")
    out = tmp_path / "converted"
    run = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "convert_kitti.py"), "--root", str(root),
                          "--out", str(out), "--split", "tiny_kitti=0000", "--version", "v1.0-tiny"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    splits = json.loads((out / "nuscenes" / "v1.0-tiny" / "splits.json").read_text())
    assert splits == {"tiny_kitti": ["0000"]}
    tables = {p.stem for p in (out / "nuscenes" / "v1.0-tiny").glob("*.json")} - {"splits"}
    assert len(tables) == 13
    assert read_sequence(out / "sequences" / "0000.json").frames[0].sample_token == "kitti-0000-000000"

    results = tmp_path / "oracle.json"
    config = REPO_ROOT / "config" / "tracker_kitti.yaml"
    subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--classifier", "oracle", "--quiet",
                    "--output", str(results), str(out / "sequences" / "0000.json")], check=True,
                   capture_output=True)
    metrics = evaluate_tracking(results, out / "nuscenes", "v1.0-tiny", "tiny_kitti", tmp_path / "eval")
    assert set(metrics["per_class"]) == {"car", "pedestrian"}
    assert metrics["overall"]["ids"] == 0
    assert metrics["overall"]["amota"] > 0.8
