#!/usr/bin/env python3
"""rostest node: the nodelet pipeline and the offline CLI are the same tracker. A sequence file is
played through the running tracker nodelet in lockstep (detections in the sensor frame, the ego
pose on /tf) and tracked by ogr3mot_track from the file; every frame must give the same tracks:
ids, classes, positions, sizes, scores and the confirmed flags (test/ros/cli_equality.test passes
the file, the config and the classifier as private params, and has the nodelet publish unconfirmed
boxes too)."""
import json
import math
import subprocess
import tempfile
import unittest
from pathlib import Path

import rospy
import rostest

from ogr3mot_tools.bag_replay import BagFrame, LockstepPlayer
from ogr3mot_tools.ros_messages import FrameConverter
from ogr3mot_tools.sequence import read_sequence

# Stamps start here: ROS time 0 means "latest" to tf, and the tracker only uses time differences.
START_S = 1000.0
# Boxes are float64 in the messages but went sensor frame -> fixed frame through tf, and scores
# are float32 on the wire: the two agree to about 1e-6 m after 40 frames, far below any decision.
POSITION_TOLERANCE_M = 1e-4
SCORE_TOLERANCE = 1e-5


def cli_tracks(sequence: Path, config: str, classifier: str) -> dict:
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "results.json"
        subprocess.run(["rosrun", "ogr3mot", "ogr3mot_track", "--config", config, "--classifier", classifier,
                        "--device", "cpu", "--quiet", "--output", str(out), str(sequence)], check=True)
        return json.loads(out.read_text())["results"]


class CliEquality(unittest.TestCase):
    def test_nodelet_and_cli_report_the_same_tracks(self) -> None:
        sequence_path = Path(rospy.get_param("~sequence"))
        config, classifier = rospy.get_param("~config"), rospy.get_param("~classifier")
        sequence = read_sequence(sequence_path)
        expected = cli_tracks(sequence_path, config, classifier)

        converter, frames = FrameConverter(), []
        for frame in sequence.frames:
            frame.timestamp += START_S
            messages = converter.convert(frame)
            frames.append(BagFrame(messages.detections.header.stamp, [messages.tf], messages.detections))
        player = LockstepPlayer()
        self.assertTrue(player.wait_for_pipeline(), "the tracker never subscribed to detections and /tf")
        replay = player.play(frames)
        self.assertEqual(replay.answered, len(frames))

        compared = 0
        for frame, message in zip(sequence.frames, replay.tracks):
            want = sorted(expected.get(frame.sample_token, []), key=lambda b: int(b["tracking_id"].rsplit("_", 1)[1]))
            got = sorted(message.tracks, key=lambda t: t.id)
            self.assertEqual([int(b["tracking_id"].rsplit("_", 1)[1]) for b in want], [t.id for t in got],
                             f"track ids of {frame.sample_token}")
            for box, track in zip(want, got):
                where = f"track {track.id} in {frame.sample_token}"
                self.assertEqual(box["tracking_name"], track.label, where)
                position = (track.pose.position.x, track.pose.position.y, track.pose.position.z)
                self.assertLess(math.dist(box["translation"], position), POSITION_TOLERANCE_M, where)
                width, length, height = box["size"]
                self.assertAlmostEqual(length, track.size.x, delta=POSITION_TOLERANCE_M, msg=where)
                self.assertAlmostEqual(width, track.size.y, delta=POSITION_TOLERANCE_M, msg=where)
                self.assertAlmostEqual(box["tracking_score"], track.tracking_score, delta=SCORE_TOLERANCE, msg=where)
                self.assertEqual(box["confirmed"], track.confirmed, where)
                compared += 1
        print(f"{compared} tracks in {len(frames)} frames equal", flush=True)
        self.assertGreater(compared, 10 * len(frames) // 2)


if __name__ == "__main__":
    rospy.init_node("cli_equality")
    rostest.rosrun("ogr3mot", "cli_equality", CliEquality)
