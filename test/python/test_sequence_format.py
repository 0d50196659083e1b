"""The sequence format: Python round trip, the C++ reader on Python-written files, clear errors."""
from __future__ import annotations

import json
import subprocess

import pytest
from conftest import linear_scene, ogr3mot_binary
from ogr3mot_tools.sequence import SequenceFormatError, read_sequence, sequence_to_json, write_sequence


def test_python_round_trip(tmp_path, scene) -> None:
    path = tmp_path / "scene.json"
    write_sequence(scene, path)
    assert read_sequence(path) == scene


def test_cpp_tracker_reads_python_written_files(tmp_path) -> None:
    paths = []
    for name in ("scene-a", "scene-b"):
        path = tmp_path / f"{name}.json"
        write_sequence(linear_scene(name), path)
        paths.append(path)
    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: oracle\n")
    results = tmp_path / "results.json"
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--output", str(results),
                          "--quiet", *map(str, paths)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    submission = json.loads(results.read_text())
    assert len(submission["results"]) == 40  # every sample, also the first (no tracks yet)
    assert submission["results"]["scene-a-000000"] == []
    last = submission["results"]["scene-b-000019"]
    assert len(last) == 3
    assert {box["tracking_name"] for box in last} == {"car"}
    assert all(isinstance(box["tracking_score"], float) for box in last)
    assert len({box["tracking_id"] for box in last}) == 3
    assert "graph generation" in run.stderr and "post-processing" in run.stderr


def test_timing_summary_gives_each_stage_mean_and_percentiles(tmp_path) -> None:
    paths = []
    for name in ("scene-a", "scene-b"):
        paths.append(tmp_path / f"{name}.json")
        write_sequence(linear_scene(name), paths[-1])
    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    timing_path = tmp_path / "timing.json"
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--output", str(tmp_path / "out.json"),
                          "--quiet", "--timing", str(timing_path), *map(str, paths)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    timing = json.loads(timing_path.read_text())
    assert timing["frames"] == 40
    stages = ("graph_build", "classify", "update")
    for stage in (*stages, "complete"):
        assert 0.0 <= timing[f"{stage}_ms_p50"] <= timing[f"{stage}_ms_p99"], stage
    # A complete frame is the sum of its stages; over 40 frames the nearest-rank p99 is the maximum.
    assert timing["complete_ms_p99"] >= max(timing[f"{stage}_ms_p99"] for stage in stages)
    assert timing["complete_ms_p99"] <= sum(timing[f"{stage}_ms_p99"] for stage in stages) + 1e-9
    assert timing["graph_build_ms_p50"] > 0.0


def broken(tmp_path, scene, mutate) -> str:
    data = sequence_to_json(scene)
    mutate(data)
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(data))
    return str(path)


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d["frames"][2]["detections"][1].pop("score"), "frames[2].detections[1]: missing field 'score'"),
    (lambda d: d["frames"][0]["detections"][0].update(**{"class": "Car"}),
     "frames[0].detections[0]: unknown class 'Car'"),
    (lambda d: d["frames"][1]["detections"][0].update(size=[1.0, -2.0, 1.0]),
     "frames[1].detections[0]: 'size' must be positive"),
    (lambda d: d["frames"][3].update(timestamp=0.0), "frames[3]: timestamps must increase"),
    (lambda d: d["frames"][4]["ground_truth"][2].update(translation=[1.0, 2.0]),
     "frames[4].ground_truth[2]: 'translation' must be a list of 3 numbers"),
    (lambda d: d.update(version=7), "top level: unsupported 'version'"),
    (lambda d: d["frames"][3].update(sample_token=d["frames"][2]["sample_token"]),
     "frames[3]: sample_token 'scene-a-000002' appears twice"),
])
def test_bad_records_name_the_file_and_record_in_python_and_cpp(tmp_path, scene, mutate, message) -> None:
    path = broken(tmp_path, scene, mutate)
    with pytest.raises(SequenceFormatError) as error:
        read_sequence(path)
    assert f"{path}: {message}" in str(error.value)

    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--output",
                          str(tmp_path / "out.json"), "--quiet", path], capture_output=True, text=True)
    assert run.returncode == 1
    assert f"{path}: {message}" in run.stderr


@pytest.mark.parametrize("arguments, message", [
    (["--jobs", "nan"], "--jobs must be a whole number from 1 to 1024"),
    (["--jobs", "4294967296"], "--jobs must be a whole number from 1 to 1024"),
    (["--output", "/nonexistent-folder/results.json"], "/nonexistent-folder/results.json: cannot write"),
    (["--timing", "/nonexistent-folder/timing.json"], "/nonexistent-folder/timing.json: cannot write"),
])
def test_bad_command_lines_fail_with_the_reason(tmp_path, scene, arguments, message) -> None:
    path = tmp_path / "scene.json"
    write_sequence(scene, path)
    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    command = [str(ogr3mot_binary()), "--config", str(config), "--output", str(tmp_path / "out.json"), "--quiet",
               *arguments, str(path)]
    run = subprocess.run(command, capture_output=True, text=True)
    assert run.returncode != 0
    assert message in run.stderr
    if "--output" in arguments:
        assert "graph generation" not in run.stderr  # refused before any tracking


def test_two_scenes_claiming_one_sample_are_refused(tmp_path) -> None:
    paths = []
    for name in ("scene-a", "scene-b"):
        sequence = linear_scene(name)
        sequence.frames[0].sample_token = "shared-token"
        paths.append(tmp_path / f"{name}.json")
        write_sequence(sequence, paths[-1])
    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--output", str(tmp_path / "out.json"),
                          "--quiet", *map(str, paths)], capture_output=True, text=True)
    assert run.returncode == 1
    assert "sample shared-token given twice (scene scene-b)" in run.stderr


def test_nan_is_not_json(tmp_path, scene) -> None:
    path = tmp_path / "nan.json"
    text = json.dumps(sequence_to_json(scene)).replace('"yaw": 0.0', '"yaw": NaN', 1)
    path.write_text(text)
    with pytest.raises(SequenceFormatError, match="not valid JSON"):
        read_sequence(path)
