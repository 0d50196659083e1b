#!/usr/bin/env python3
"""rostest node: plays a bag of scripts/make_bag.py through the running pipeline in lockstep and
fails when the tracks got worse than the recorded thresholds: frames answered, MOTA against the
bag's ground truth, ID switches (test/ros/bag_regression.test passes them as private params)."""
import unittest

import rospy
import rostest

from ogr3mot_tools.bag_replay import LockstepPlayer, clear_mot, read_bag_frames, summary


class BagRegression(unittest.TestCase):
    def test_tracks_of_the_bag_meet_the_recorded_thresholds(self) -> None:
        bag = rospy.get_param("~bag")
        min_mota = float(rospy.get_param("~min_mota"))
        max_id_switches = int(rospy.get_param("~max_id_switches"))
        min_answered = float(rospy.get_param("~min_answered", 1.0))
        player = LockstepPlayer(answer_timeout_s=float(rospy.get_param("~answer_timeout", 30.0)))
        self.assertTrue(player.wait_for_pipeline(), "the tracker never subscribed to detections and /tf")
        replay = player.play(read_bag_frames(bag))
        mot = clear_mot(replay.scored)
        report = summary(replay, mot)
        print(f"bag regression on {bag}:\n{report}", flush=True)
        self.assertGreaterEqual(replay.answered / max(1, replay.frames), min_answered, report)
        self.assertGreaterEqual(mot.mota, min_mota, report)
        self.assertLessEqual(mot.id_switches, max_id_switches, report)
        # The nodelet's default keeps boxes reported only for ranking off the topic a planner reads.
        self.assertEqual(replay.unconfirmed, 0, report)


if __name__ == "__main__":
    rospy.init_node("bag_regression")
    rostest.rosrun("ogr3mot", "bag_regression", BagRegression)
