#!/usr/bin/env python3
"""rostest node: the tracker's dynamic_reconfigure server starts from the loaded YAML's
thresholds (the test launch loads kitti_nmp.yaml: node 0.4, edge 0.4, min score 0, max time
since update of tracker_kitti.yaml), not from the .cfg defaults (0.5 / 0.5), and a new value
is in force once the next frame is tracked (the tracker's diagnostics say which values run)."""
import time
import unittest
from pathlib import Path

import rospkg
import rospy
import rostest
import torch
from diagnostic_msgs.msg import DiagnosticArray
from dynamic_reconfigure.client import Client
from geometry_msgs.msg import Vector3
from ogr3mot.msg import Detection3D, Detection3DArray, Track3DArray
from ogr3mot_tools.nmp import weights_digest

SERVER = "/ogr3mot_tracker"
PACKAGE = Path(rospkg.RosPack().get_path("ogr3mot"))
MODEL = PACKAGE / "models" / "kitti.pt"  # kitti_nmp.yaml's model


class TrackerTuning(unittest.TestCase):
    def setUp(self) -> None:
        self.diagnostics, self.tracks = {}, []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: self.diagnostics.update(
            {e.key: e.value for s in m.status if s.name.endswith(": tracker") for e in s.values}))
        rospy.Subscriber("/tracks", Track3DArray, self.tracks.append)
        self.detections = rospy.Publisher("/detections", Detection3DArray, queue_size=10)
        self.client = Client(SERVER, timeout=30.0)

    def wait_for(self, condition, timeout_s: float = 20.0) -> bool:
        deadline = time.time() + timeout_s
        while time.time() < deadline and not condition():
            time.sleep(0.05)
        return condition()

    def frame(self, k: int) -> None:
        message = Detection3DArray()
        message.header.stamp = rospy.Time.from_sec(100.0 + 0.1 * k)
        message.header.frame_id = "odom"
        detection = Detection3D(label="car", score=0.9, size=Vector3(4.2, 1.8, 1.5))
        detection.pose.position.x, detection.pose.orientation.w = 10.0 + 0.1 * k, 1.0
        message.detections.append(detection)
        self.detections.publish(message)

    def test_starts_from_the_yaml_and_applies_a_new_value_from_the_next_frame(self) -> None:
        configuration = self.client.get_configuration(timeout=10.0)
        self.assertAlmostEqual(configuration["node_threshold"], 0.4, places=6)
        self.assertAlmostEqual(configuration["edge_threshold"], 0.4, places=6)
        self.assertAlmostEqual(rospy.get_param(SERVER + "/node_threshold"), 0.4, places=6)
        self.assertTrue(self.wait_for(lambda: "node threshold" in self.diagnostics), "no tracker diagnostics")
        self.assertAlmostEqual(float(self.diagnostics["node threshold"]), 0.4, places=5)
        self.assertAlmostEqual(float(self.diagnostics["edge threshold"]), 0.4, places=5)
        # The diagnostics name the model by its weights: the digest Python computes of the file.
        self.assertEqual(self.diagnostics["model weights (sha256)"], weights_digest(torch.jit.load(str(MODEL))))

        self.client.update_configuration({"node_threshold": 0.65, "max_time_since_update": 2.5})
        self.assertTrue(self.wait_for(lambda: self.detections.get_num_connections() > 0))
        for k in range(3):
            self.frame(k)
            self.assertTrue(self.wait_for(lambda: len(self.tracks) > k), "no tracks for a frame")
        self.assertTrue(self.wait_for(lambda: float(self.diagnostics["node threshold"]) > 0.6))
        self.assertAlmostEqual(float(self.diagnostics["node threshold"]), 0.65, places=5)
        self.assertAlmostEqual(float(self.diagnostics["max time since update (s)"]), 2.5, places=5)
        self.assertAlmostEqual(float(self.diagnostics["edge threshold"]), 0.4, places=5)  # untouched

        # The .cfg clamps to its ranges, which are the tracker's (test_tracker_tuning.cpp).
        applied = self.client.update_configuration({"node_threshold": 1.5})
        self.assertAlmostEqual(applied["node_threshold"], 1.0, places=6)


if __name__ == "__main__":
    rospy.init_node("tracker_tuning_check")
    rostest.rosrun("ogr3mot", "tracker_tuning", TrackerTuning)
