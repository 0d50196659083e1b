#!/usr/bin/env python3
"""rostest node: the tracker on simulated time (/use_sim_time, a /clock publisher as rosbag play
--clock is): frames are tracked under their own stamps, the end-to-end latency is measured on the
ROS clock (about 0 when the clock stands at the frame's stamp, not the ~1.8e9 s that a wall
clock would give), and a clock that jumps back (a looped bag) resets the tracker once."""
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3
from ogr3mot.msg import Detection3D, Detection3DArray, Track3DArray
from rosgraph_msgs.msg import Clock

START = 1000.0


def frame(stamp: float, k: int) -> Detection3DArray:
    message = Detection3DArray()
    message.header.stamp = rospy.Time.from_sec(stamp)
    message.header.frame_id = "odom"
    for n in range(3):
        detection = Detection3D(label="car", score=0.9, size=Vector3(1.8, 4.2, 1.5))
        detection.pose.position.x, detection.pose.position.y = 10.0 + 1.0 * k * 0.1, 5.0 * n
        detection.pose.orientation.w = 1.0
        message.detections.append(detection)
    return message


class SimTime(unittest.TestCase):
    def test_frames_are_tracked_and_timed_on_the_ros_clock(self) -> None:
        self.assertTrue(rospy.get_param("/use_sim_time"))
        diagnostics, tracks = {}, []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: diagnostics.update(
            {e.key: e.value for s in m.status if s.name.endswith(": tracker") for e in s.values}))
        rospy.Subscriber("/tracks", Track3DArray, tracks.append)
        clock = rospy.Publisher("/clock", Clock, queue_size=10)
        detections = rospy.Publisher("/detections", Detection3DArray, queue_size=10)
        deadline = time.time() + 30.0  # wall time: rospy's own clock stands still until /clock runs
        while (detections.get_num_connections() == 0 or clock.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.05)

        def play(stamps: list) -> None:
            for k, stamp in enumerate(stamps):
                clock.publish(Clock(clock=rospy.Time.from_sec(stamp)))
                time.sleep(0.01)
                detections.publish(frame(stamp, k))
                wait = time.time() + 2.0
                while time.time() < wait and not (tracks and tracks[-1].header.stamp == rospy.Time.from_sec(stamp)):
                    time.sleep(0.002)

        first = [START + 0.1 * k for k in range(60)]
        play(first)
        self.assertEqual(tracks[-1].header.stamp, rospy.Time.from_sec(first[-1]))
        self.assertEqual(len(tracks[-1].tracks), 3)
        self.assertLess(float(diagnostics["end-to-end latency (s, max)"]), 1.0, diagnostics)
        self.assertEqual(int(diagnostics["tracker resets (time jumped back)"]), 0)

        play([START + 0.1 * k for k in range(30)])  # the bag loops: the clock jumps back 6 s
        time.sleep(0.1)
        clock.publish(Clock(clock=rospy.Time.from_sec(START + 10.0)))  # a diagnostics period on
        wait = time.time() + 10.0
        while time.time() < wait and int(diagnostics.get("tracker resets (time jumped back)", 0)) == 0:
            time.sleep(0.05)
        self.assertEqual(int(diagnostics["tracker resets (time jumped back)"]), 1, diagnostics)
        self.assertEqual(len(tracks[-1].tracks), 3)  # tracked again after the reset


if __name__ == "__main__":
    rospy.init_node("sim_time_check")
    rostest.rosrun("ogr3mot", "sim_time", SimTime)
