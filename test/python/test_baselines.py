"""The baseline trackers (docs/baselines.md): their association geometry and their tracks on
scenes whose answer is known."""
from __future__ import annotations

import dataclasses
from collections import defaultdict

import pytest
from conftest import linear_scene
from ogr3mot_tools.baselines import BASELINES
from ogr3mot_tools.baselines.common import ro_gdiou_bev
from ogr3mot_tools.baselines.mctrack import KITTI_PROFILE, NUSCENES_PROFILE, MCTrackTracker
from ogr3mot_tools.sequence import Box


def box(x: float, y: float, width: float = 2.0, length: float = 4.0, yaw: float = 0.0) -> Box:
    return Box((x, y, 0.0), (width, length, 1.5), yaw)


def test_ro_gdiou_is_one_for_the_same_box_and_falls_with_distance() -> None:
    assert ro_gdiou_bev(box(0, 0), box(0, 0), 1.0, 1.0) == pytest.approx(1.0)
    values = [ro_gdiou_bev(box(0, 0), box(dx, 0), 1.0, 1.0) for dx in (1.0, 3.0, 6.0, 30.0, 100.0)]
    assert values == sorted(values, reverse=True)
    assert values[-1] < -1.8  # far apart: almost -(w1 + w2)


def test_ro_gdiou_of_aligned_boxes_by_hand() -> None:
    # Boxes 4 m long along x, 2 m wide, 2 m apart along x: IoU 4/12, enclosing 6 x 2 = 12 m^2
    # (no empty part), squared centre distance 4 over the squared diagonal 36 + 4.
    expected = 4.0 / 12.0 - 0.5 * 0.0 - 1.5 * 4.0 / 40.0
    assert ro_gdiou_bev(box(0, 0), box(2, 0), 0.5, 1.5) == pytest.approx(expected)
    # Symmetric, and a box turned by 180 degrees is the same box.
    assert ro_gdiou_bev(box(2, 0), box(0, 0), 0.5, 1.5) == pytest.approx(expected)
    assert ro_gdiou_bev(box(0, 0), box(2, 0, yaw=3.141592653589793), 0.5, 1.5) == pytest.approx(expected)


def ids_per_object(sequence, tracker) -> dict[str, set[int]]:
    """Track ids each ground-truth object was reported under (detections are exact, so a track's
    box is matched to the detection it came from by position)."""
    ids = defaultdict(set)
    for frame in sequence.frames:
        outputs = tracker.step(frame.timestamp, frame.detections)
        assert len(outputs) == len(frame.detections)
        for output in outputs:
            nearest = min(frame.detections, key=lambda d: sum(
                (p - q) ** 2 for p, q in zip(d.box.translation[:2], output.box.translation[:2])))
            ids[nearest.gt_instance].add(output.track_id)
    return ids


@pytest.mark.parametrize("name", sorted(BASELINES))
def test_every_baseline_keeps_one_id_per_object_on_a_clean_scene(name) -> None:
    sequence = linear_scene("clean", num_frames=20, num_objects=3)
    ids = ids_per_object(sequence, BASELINES[name]())
    assert len(ids) == 3
    assert all(len(v) == 1 for v in ids.values()), dict(ids)


def without_velocity(sequence):
    for frame in sequence.frames:
        frame.detections = [dataclasses.replace(d, velocity=None) for d in frame.detections]
    sequence.detector_has_velocity = False
    return sequence


def test_mctrack_picks_its_profile_from_the_detections() -> None:
    with_velocity, tracker = linear_scene("v", num_frames=3), MCTrackTracker()
    for frame in with_velocity.frames:
        tracker.step(frame.timestamp, frame.detections)
    assert tracker.profile is NUSCENES_PROFILE
    # At 10 Hz without velocities (KITTI): the constant-acceleration filter, greedy matching.
    plain, tracker = without_velocity(linear_scene("p", num_frames=100, period=0.1)), MCTrackTracker()
    ids = ids_per_object(plain, tracker)
    assert tracker.profile is KITTI_PROFILE
    assert all(len(v) == 1 for v in ids.values()), dict(ids)
    # Its velocity estimate converges to the cars' speeds (1, 2, 3 m/s) without a measurement.
    speeds = sorted(t.position.x[2] for t in tracker.tracks)
    assert speeds == pytest.approx([1.0, 2.0, 3.0], rel=0.01)


def test_mctrack_drops_low_scores_and_ends_tracks_after_their_coast_time() -> None:
    sequence = without_velocity(linear_scene("gap", num_frames=60, period=0.1, num_objects=1))
    coast = KITTI_PROFILE.classes["car"].max_coast_s
    # The car is missed for a little less than the coast time, then for longer than it.
    short_gap, long_gap = range(10, 10 + int(coast / 0.1) - 1), range(30, 30 + int(coast / 0.1) + 2)
    for k in [*short_gap, *long_gap]:
        sequence.frames[k].detections = []
    sequence.frames[5].detections[0].score = KITTI_PROFILE.classes["car"].input_score - 0.01
    tracker, reported = MCTrackTracker(), []
    for frame in sequence.frames:
        reported.append([t.track_id for t in tracker.step(frame.timestamp, frame.detections)])
    assert reported[5] == []  # below the input score
    assert reported[9] == reported[10 + len(short_gap)] == [1]  # the short gap bridged
    assert reported[30 + len(long_gap)] == [2]  # a new track after the long one
