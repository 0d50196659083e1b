"""Official-devkit scoring through scripts/evaluate.py on generated nuScenes-schema data."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import REPO_ROOT, linear_scene
from ogr3mot_tools.evaluation import evaluate_tracking
from ogr3mot_tools.nuscenes_schema import write_nuscenes_dataset
from ogr3mot_tools.results import result_box, write_results

VERSION = "v1.0-synthetic"


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("nuscenes")
    scenes = [linear_scene("scene-a"), linear_scene("scene-b")]
    write_nuscenes_dataset(root, VERSION, scenes, {"tiny_val": ["scene-a", "scene-b"]})
    return root, scenes


def submit_ground_truth(scenes, path, relabel=lambda scene, k, instance: instance) -> None:
    samples = []
    for scene in scenes:
        for k, frame in enumerate(scene.frames):
            samples.append((frame.sample_token, [
                result_box(frame.sample_token, relabel(scene.scene, k, g.instance), g.box,
                           g.velocity, g.object_class, 1.0) for g in frame.ground_truth]))
    write_results(path, samples)


def test_ground_truth_as_tracks_is_perfect(dataset, tmp_path) -> None:
    root, scenes = dataset
    results = tmp_path / "gt.json"
    submit_ground_truth(scenes, results)
    metrics = evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "eval")
    overall = metrics["overall"]
    assert overall["amota"] > 0.99
    assert overall["hota"] == pytest.approx(1.0)
    assert overall["idf1"] == pytest.approx(1.0)
    assert overall["ids"] == 0
    assert list(metrics["per_class"]) == ["car"]


def test_confirmed_only_leaves_out_the_boxes_reported_for_ranking(dataset, tmp_path) -> None:
    root, scenes = dataset
    results = tmp_path / "gt_and_clutter.json"
    submit_ground_truth(scenes, results)
    data = json.loads(results.read_text())
    for boxes in data["results"].values():
        for box in boxes:
            box["confirmed"] = True
        clutter = dict(boxes[0], tracking_id="clutter", translation=[30.0, 30.0, 1.0], tracking_score=0.2)
        boxes.append(dict(clutter, confirmed=False))
    results.write_text(json.dumps(data))
    everything = evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "all")["overall"]
    confirmed = evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "confirmed",
                                  confirmed_only=True)["overall"]
    assert everything["hota"] < 0.95  # the clutter counts as false positives
    assert confirmed["hota"] == pytest.approx(1.0)
    assert confirmed["amota"] > 0.99


def test_results_without_any_box_score_zero_instead_of_crashing_the_devkit(dataset, tmp_path) -> None:
    root, scenes = dataset
    results = tmp_path / "empty.json"
    write_results(results, [(frame.sample_token, []) for scene in scenes for frame in scene.frames])
    metrics = evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "eval")
    assert metrics["overall"]["amota"] == 0.0 and metrics["overall"]["mota"] == 0.0
    assert metrics["note"] == "no tracks at all"


def test_injected_id_switches_are_counted(dataset, tmp_path) -> None:
    root, scenes = dataset

    def relabel(scene: str, k: int, instance: str) -> str:
        if scene != "scene-a":
            return instance
        if instance.endswith("obj0") and k >= 8:
            return instance + "-new"  # one switch
        if k >= 12 and instance.endswith(("obj1", "obj2")):  # obj1 and obj2 swap ids: two switches
            return instance[:-1] + ("2" if instance.endswith("1") else "1")
        return instance

    results = tmp_path / "switched.json"
    submit_ground_truth(scenes, results, relabel)
    metrics = evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "eval")
    assert metrics["overall"]["ids"] == 3
    assert metrics["overall"]["idf1"] < 1.0


def test_evaluate_script_writes_json_markdown_and_plot(dataset, tmp_path) -> None:
    root, scenes = dataset
    results = tmp_path / "gt.json"
    submit_ground_truth(scenes, results)
    out = tmp_path / "report"
    run = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "evaluate.py"), "--results", str(results),
                          "--dataroot", str(root), "--version", VERSION, "--split", "tiny_val",
                          "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "| **overall** |" in run.stdout
    assert json.loads((out / "metrics.json").read_text())["overall"]["ids"] == 0
    assert (out / "metrics.md").read_text().startswith("| class |")
    assert (out / "per_class.png").stat().st_size > 1000


def test_missing_samples_are_refused_by_the_devkit(dataset, tmp_path) -> None:
    root, scenes = dataset
    results = tmp_path / "partial.json"
    submit_ground_truth(scenes[:1], results)
    with pytest.raises(Exception):
        evaluate_tracking(results, root, VERSION, "tiny_val", tmp_path / "eval")
