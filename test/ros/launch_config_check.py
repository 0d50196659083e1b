#!/usr/bin/env python3
"""rostest node: reads the tracker's diagnostics and checks the classifier, model and device it runs."""
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray


class LaunchConfig(unittest.TestCase):
    def test_the_tracker_runs_the_configs_classifier_and_model(self) -> None:
        values = {}

        def read(message: DiagnosticArray) -> None:
            for status in message.status:
                if status.name.endswith(": tracker"):
                    values.update({entry.key: entry.value for entry in status.values})

        rospy.Subscriber("/diagnostics", DiagnosticArray, read)
        deadline = time.time() + 60.0
        while "classifier" not in values and time.time() < deadline:
            time.sleep(0.2)
        self.assertEqual(values.get("classifier"), rospy.get_param("~classifier"), values)
        self.assertTrue(values.get("model path", "").endswith(rospy.get_param("~model_suffix")), values)
        if rospy.get_param("~check_device_in_use", False):
            # Debian ships one torch build for Python and C++; without CUDA a cuda config runs on the CPU.
            import torch

            device = values.get("device in use", "")
            if torch.cuda.is_available():
                self.assertTrue(device.startswith("cuda:0 ("), values)
            else:
                self.assertEqual(device, "cpu", values)


if __name__ == "__main__":
    rospy.init_node("launch_config_check")
    rostest.rosrun("ogr3mot", "launch_config", LaunchConfig)
