"""Pseudo labels: a tracker's confident tracks become the ground truth of an unlabelled sequence."""
from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import pytest
from conftest import REPO_ROOT, linear_scene, ogr3mot_binary
from ogr3mot_tools.nuscenes_schema import yaw_to_quaternion
from ogr3mot_tools.pseudo_labels import (IGNORED_PREFIX, confident_tracks, doubtful_tracks, label_sequence,
                                         quaternion_to_yaw)
from ogr3mot_tools.results import result_box
from ogr3mot_tools.sequence import Box, Detection, read_sequence, write_sequence


def test_quaternion_to_yaw_inverts_yaw_to_quaternion() -> None:
    for yaw in (-3.0, -1.0, 0.0, 0.5, 3.0):
        assert quaternion_to_yaw(yaw_to_quaternion(yaw)) == pytest.approx(yaw)


def boxes_of_track(track_id: str, frames: range, score: float, confirmed: bool = True) -> list[dict]:
    box = Box((0.0, 0.0, 0.0), (1.9, 4.5, 1.6), 0.0)
    return [{**result_box(f"s-{f}", track_id, box, (0.0, 0.0), "car", score), "confirmed": confirmed}
            for f in frames]


def test_confident_tracks_need_enough_confirmed_boxes_and_score() -> None:
    boxes = (boxes_of_track("long", range(6), 0.8) + boxes_of_track("short", range(4), 0.9)
             + boxes_of_track("weak", range(6), 0.3) + boxes_of_track("tentative", range(6), 0.9, False)
             + boxes_of_track("half", range(3), 0.9) + boxes_of_track("half", range(3, 6), 0.9, False))
    results: dict[str, list[dict]] = {}
    for box in boxes:
        results.setdefault(box["sample_token"], []).append(box)
    assert set(confident_tracks(results, min_boxes=5, min_score=0.5)) == {"long"}
    assert set(confident_tracks(results, min_boxes=3, min_score=0.5)) == {"long", "short", "half"}


def test_labels_replace_the_old_ground_truth() -> None:
    sequence = linear_scene("s", num_frames=6, num_objects=2)
    clutter = Detection(Box((50.0, 50.0, 0.8), (1.9, 4.5, 1.6), 0.0), "car", 0.9, None, "s-obj0")
    sequence.frames[0].detections.append(clutter)
    track = [{**result_box(frame.sample_token, "7", frame.ground_truth[1].box, (0.0, 0.0), "car", 0.8),
              "confirmed": True} for frame in sequence.frames]
    assert label_sequence(sequence, {"7": track}) == 6
    for frame in sequence.frames:
        assert [g.instance for g in frame.ground_truth] == ["pseudo-7"]
        assert [d.gt_instance for d in frame.detections[:2]] == [None, "pseudo-7"]
    assert clutter.gt_instance is None


def test_doubts_are_ignored_not_negative() -> None:
    """Detections of the tracker's other tracks, and lone ones that score high, are marked
    ignored; lone low-score detections stay negatives."""
    sequence = linear_scene("s", num_frames=6, num_objects=2)
    lone_high = Detection(Box((50.0, 50.0, 0.8), (1.9, 4.5, 1.6), 0.0), "car", 0.9)
    lone_low = Detection(Box((-50.0, 50.0, 0.8), (1.9, 4.5, 1.6), 0.0), "car", 0.2)
    sequence.frames[2].detections += [lone_high, lone_low]
    results: dict[str, list[dict]] = {}
    for object_index, (track_id, score) in enumerate((("7", 0.8), ("8", 0.3))):
        for frame in sequence.frames:
            box = frame.ground_truth[object_index].box
            results.setdefault(frame.sample_token, []).append(
                {**result_box(frame.sample_token, track_id, box, (0.0, 0.0), "car", score), "confirmed": True})
    tracks, doubtful = confident_tracks(results, 5, 0.5), doubtful_tracks(results, 5, 0.5)
    assert set(tracks) == {"7"} and set(doubtful) == {"8"}
    label_sequence(sequence, tracks, doubtful, doubt_score=0.5)
    for frame in sequence.frames:
        assert [d.gt_instance for d in frame.detections[:2]] == ["pseudo-7", f"{IGNORED_PREFIX}8"]
    assert lone_high.gt_instance.startswith(IGNORED_PREFIX) and lone_low.gt_instance is None


def test_tracker_results_label_a_stripped_sequence_like_its_ground_truth(tmp_path) -> None:
    labelled = linear_scene("scene-p", num_frames=20, num_objects=3)
    stripped = replace(labelled, frames=[replace(f, ground_truth=[], detections=[
        replace(d, gt_instance=None) for d in f.detections]) for f in labelled.frames])
    sequence_path = tmp_path / "in" / "scene-p.json"
    sequence_path.parent.mkdir()
    write_sequence(stripped, sequence_path)
    config = tmp_path / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    results = tmp_path / "results.json"
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(config), "--output", str(results),
                          "--quiet", str(sequence_path)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    run = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "pseudo_label.py"), "--results",
                          str(results), "--out", str(tmp_path / "out"), str(sequence_path)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "3 tracks kept" in run.stdout
    pseudo = read_sequence(tmp_path / "out" / "scene-p.json")
    # Every pseudo object is one real object: the tracker's identities partition the detections
    # as the ground truth does.
    pairs = {(d.gt_instance, truth.gt_instance)
             for frame, real in zip(pseudo.frames, labelled.frames)
             for d, truth in zip(frame.detections, real.detections) if d.gt_instance is not None}
    assert len(pairs) == 3 and len({p for p, _ in pairs}) == 3 and len({r for _, r in pairs}) == 3
    labelled_detections = sum(d.gt_instance is not None for f in pseudo.frames for d in f.detections)
    assert labelled_detections >= 0.9 * 3 * 20
    assert len(pseudo.frames) == 20
