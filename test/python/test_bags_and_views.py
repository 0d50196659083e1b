"""Bags from sequence files (scripts/make_bag.py) and the offline bird's-eye views (ogr3mot_bev,
scripts/bev_gif.py): the bag holds per frame the ego tf, the detections in the sensor frame (tf
puts them back where the sequence has them) and the ground truth with stable ids."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import REPO_ROOT, linear_scene, ogr3mot_binary
from ogr3mot_tools.ros_messages import rotation_matrix
from ogr3mot_tools.sequence import write_sequence


@pytest.fixture
def moving_scene(tmp_path):
    scene = linear_scene("scene-bag", num_frames=6)
    for k, frame in enumerate(scene.frames):  # the ego drives and turns
        frame.ego_translation = (2.0 * k, 1.0 * k, 0.0)
        yaw = 0.1 * k
        frame.ego_rotation = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    path = tmp_path / "scene.json"
    write_sequence(scene, path)
    return scene, path


def test_a_bag_holds_tf_detections_in_the_sensor_frame_and_ground_truth(moving_scene, tmp_path) -> None:
    import rosbag

    scene, path = moving_scene
    bag_path = tmp_path / "scene.bag"
    subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "make_bag.py"), "--out", str(bag_path), str(path)],
                   check=True, capture_output=True)
    with rosbag.Bag(str(bag_path)) as bag:
        messages = list(bag.read_messages())
    topics = [topic for topic, _, _ in messages]
    assert topics.count("/tf") == topics.count("/detections") == topics.count("/ground_truth") == 6
    tfs = [m for t, m, _ in messages if t == "/tf"]
    detections = [m for t, m, _ in messages if t == "/detections"]
    truths = [m for t, m, _ in messages if t == "/ground_truth"]
    for k, (tf, det, truth) in enumerate(zip(tfs, detections, truths)):
        transform = tf.transforms[0]
        assert (transform.header.frame_id, transform.child_frame_id, det.header.frame_id) == ("odom", "base_link",
                                                                                              "base_link")
        assert det.header.stamp == truth.header.stamp == transform.header.stamp
        r = transform.transform.rotation
        rotation = rotation_matrix((r.w, r.x, r.y, r.z))
        origin = np.array([transform.transform.translation.x, transform.transform.translation.y, 0.0])
        for message, expected in zip(det.detections, scene.frames[k].detections):
            p = message.pose.position
            world = rotation @ np.array([p.x, p.y, p.z]) + origin
            np.testing.assert_allclose(world, expected.box.translation, atol=1e-9)
            assert message.size.x == pytest.approx(expected.box.size[1])  # length along the heading
            assert message.label == "car" and message.has_velocity
        assert [t.id for t in truth.tracks] == [1, 2, 3]  # one id per instance, stable over frames
    assert (detections[1].header.stamp - detections[0].header.stamp).to_sec() == pytest.approx(0.5)


def test_bird_eye_views_are_written_as_png_video_frames_and_gif(moving_scene, tmp_path) -> None:
    _, path = moving_scene
    bev = ogr3mot_binary().parent / "ogr3mot_bev"
    results = tmp_path / "results.json"
    subprocess.run([str(ogr3mot_binary()), "--config", str(REPO_ROOT / "config" / "tracker.yaml"), "--quiet",
                    "--output", str(results), str(path)], check=True, capture_output=True)
    for output in ("view.png", "view.mp4", "frames"):
        subprocess.run([str(bev), "--sequence", str(path), "--results", str(results), "--output",
                        str(tmp_path / output), "--size", "300"], check=True, capture_output=True)
    assert (tmp_path / "view.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "view.mp4").stat().st_size > 1000
    assert len(list((tmp_path / "frames").glob("frame-*.png"))) == 6
    gif = tmp_path / "view.gif"
    subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "bev_gif.py"), "--sequence", str(path), "--results",
                    str(results), "--out", str(gif), "--binary", str(bev)], check=True, capture_output=True)
    assert gif.read_bytes()[:6] == b"GIF89a"
    failed = subprocess.run([str(bev), "--sequence", str(path), "--output", str(tmp_path / "x.png"), "--frame", "99"],
                            capture_output=True, text=True)
    assert failed.returncode == 1 and "--frame beyond" in failed.stderr
