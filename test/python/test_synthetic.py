"""A generated synthetic set meets the statistics that docs/synthetic.md promises."""
from __future__ import annotations

import math
from collections import defaultdict

import numpy as np
import pytest
from ogr3mot_tools.synthetic import CLASS_PROFILES, DetectorModel, SceneConfig, generate_scene


@pytest.fixture(scope="module")
def scenes():
    return [generate_scene(f"stats-{i}", 100 + i, SceneConfig(objects=60)) for i in range(6)]


def matched_pairs(scenes):
    for scene in scenes:
        for frame in scene.frames:
            truth = {g.instance: g for g in frame.ground_truth}
            ego = np.array(frame.ego_translation[:2])
            for d in frame.detections:
                if d.gt_instance is not None:
                    g = truth[d.gt_instance]
                    yield d, g, float(np.linalg.norm(np.array(g.box.translation[:2]) - ego))


def test_is_seeded_and_at_two_hertz() -> None:
    a, b = generate_scene("s", 7), generate_scene("s", 7)
    assert a == b
    assert a != generate_scene("s", 8)
    assert [f.timestamp for f in a.frames[:3]] == [0.0, 0.5, 1.0]
    assert a.detector_has_velocity


def test_all_seven_classes_with_their_sizes(scenes) -> None:
    sizes = defaultdict(list)
    for scene in scenes:
        for g in scene.frames[0].ground_truth:
            sizes[g.object_class].append(g.box.size)
    assert set(sizes) == set(CLASS_PROFILES)
    for name, values in sizes.items():
        assert np.mean(values, axis=0) == pytest.approx(CLASS_PROFILES[name]["size"], rel=0.15), name


def test_speeds_per_class(scenes) -> None:
    speeds = defaultdict(list)
    for scene in scenes:
        for g in scene.frames[0].ground_truth:
            speed = math.hypot(*g.velocity)
            if speed > 0.1:
                speeds[g.object_class].append(speed)
    for name in ("car", "pedestrian"):
        assert np.mean(speeds[name]) == pytest.approx(CLASS_PROFILES[name]["speed"], rel=0.3), name


def test_recall_falls_with_range(scenes) -> None:
    detected, total = defaultdict(int), defaultdict(int)
    for scene in scenes:
        for frame in scene.frames:
            ego = np.array(frame.ego_translation[:2])
            seen = {d.gt_instance for d in frame.detections}
            for g in frame.ground_truth:
                band = int(np.linalg.norm(np.array(g.box.translation[:2]) - ego) // 20)
                total[band] += 1
                detected[band] += g.instance in seen
    recall = {band: detected[band] / total[band] for band in (0, 1, 2)}
    assert 0.7 < recall[0] <= 0.95
    assert recall[0] > recall[1] > recall[2]


def test_position_noise_grows_with_range(scenes) -> None:
    near, far = [], []
    for d, g, distance in matched_pairs(scenes):
        error = float(np.linalg.norm(np.subtract(d.box.translation[:2], g.box.translation[:2])))
        (near if distance < 15 else far if distance > 40 else []).append(error)
    model = DetectorModel()
    # The planar error of an isotropic 2D Gaussian has mean sigma * sqrt(pi / 2).
    assert np.mean(near) == pytest.approx((model.position_noise_near + model.position_noise_per_m * 8)
                                          * math.sqrt(math.pi / 2), rel=0.3)
    assert np.mean(far) > 1.5 * np.mean(near)


def test_false_positives_duplicates_and_static_structures(scenes) -> None:
    frames = [f for s in scenes for f in s.frames]
    unmatched = [sum(d.gt_instance is None for d in f.detections) for f in frames]
    model = DetectorModel()
    expected = model.false_positives_per_frame + model.persistent_false_positives * model.persistent_detection_rate
    assert np.mean(unmatched) == pytest.approx(expected, rel=0.25)
    fp_scores = [d.score for f in frames for d in f.detections if d.gt_instance is None]
    tp_scores = [d.score for f in frames for d in f.detections if d.gt_instance is not None]
    assert np.mean(fp_scores) < np.mean(tp_scores) - 0.2
    # Duplicates: an unmatched detection exactly on a matched one of another class.
    duplicates = sum(1 for f in frames for d in f.detections if d.gt_instance is None and any(
        o.gt_instance is not None and o.box == d.box and o.object_class != d.object_class for o in f.detections))
    assert duplicates > 0
    # Static structures: the same world position detected again and again.
    positions = defaultdict(int)
    for f in frames:
        for d in f.detections:
            if d.gt_instance is None:
                positions[(round(d.box.translation[0], 3), round(d.box.translation[1], 3))] += 1
    assert max(positions.values()) >= 10


def test_velocity_estimates_are_noisy_truth(scenes) -> None:
    errors = [np.subtract(d.velocity, g.velocity) for d, g, _ in matched_pairs(scenes)]
    assert np.std(np.array(errors)) == pytest.approx(DetectorModel().velocity_noise, rel=0.15)


def test_held_out_detector_profiles_differ_from_the_default_where_documented() -> None:
    from ogr3mot_tools.synthetic import HELD_OUT_PROFILES

    assert len(HELD_OUT_PROFILES) >= 4
    config = SceneConfig(duration_s=10.0, objects=20)
    default = [d for f in generate_scene("p", 3, config).frames for d in f.detections]
    low = [d for f in generate_scene("p", 3, SceneConfig(duration_s=10.0, objects=20,
                                                         detector=HELD_OUT_PROFILES["low_confidence"])).frames
           for d in f.detections]
    assert max(d.score for d in low) <= 0.6 < max(d.score for d in default)
    blind = generate_scene("p", 3, SceneConfig(duration_s=10.0, objects=20,
                                               detector=HELD_OUT_PROFILES["short_sighted_no_velocity"]))
    assert not blind.detector_has_velocity
    assert all(d.velocity is None for f in blind.frames for d in f.detections)
    assert sum(len(f.detections) for f in blind.frames) < len(default)


def test_domain_randomisation_stays_in_the_training_range_and_the_held_out_profiles_outside() -> None:
    from ogr3mot_tools.synthetic import HELD_OUT_PROFILES, TRAINING_RANGE, outside_training_range, randomised_detector

    assert outside_training_range(DetectorModel()) == []
    for name, profile in HELD_OUT_PROFILES.items():
        assert outside_training_range(profile), name
    rng = np.random.default_rng(5)
    drawn = [randomised_detector(rng) for _ in range(300)]
    assert all(outside_training_range(d) == [] for d in drawn)
    for axis, (low, high) in TRAINING_RANGE.items():  # the draws cover each range
        values = [getattr(d, axis) for d in drawn]
        assert min(values) < low + 0.2 * (high - low) and max(values) > high - 0.2 * (high - low), axis
    assert 0.5 < np.mean([d.has_velocity for d in drawn]) < 0.8
