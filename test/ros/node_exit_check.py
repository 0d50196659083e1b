#!/usr/bin/env python3
"""rostest node: the plain tracker node (ogr3mot_tracker_node) with a config it cannot use exits
with status 1 and says why, instead of aborting or hanging (docs/reliability.md)."""
import subprocess
import unittest

import rospy
import rostest


class NodeExit(unittest.TestCase):
    def run_node(self, name: str, *params: str) -> subprocess.CompletedProcess:
        # One node name per case: private parameters stay on the parameter server.
        return subprocess.run(["rosrun", "ogr3mot", "ogr3mot_tracker_node", f"__name:={name}", *params],
                              capture_output=True, text=True, timeout=60)

    def test_a_missing_config_file_ends_the_node_with_status_1_and_the_reason(self) -> None:
        result = self.run_node("no_config", "_config_file:=/nonexistent/tracker.yaml")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("cannot start", result.stdout + result.stderr)
        self.assertIn("no such configuration file", result.stdout + result.stderr)

    def test_a_missing_model_ends_the_node_with_status_1_and_the_file_named(self) -> None:
        result = self.run_node("no_model", "_classifier:=nmp", "_model_path:=/nonexistent/model.pt", "_device:=cpu")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("/nonexistent/model.pt", result.stdout + result.stderr)


if __name__ == "__main__":
    rospy.init_node("node_exit_check")
    rostest.rosrun("ogr3mot", "node_exit", NodeExit)
