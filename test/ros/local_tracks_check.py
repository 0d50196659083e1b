#!/usr/bin/env python3
"""rostest node: with ~output_frame the tracker publishes every tracks message a second time on
local_tracks, in that frame at the same stamp: each track's position, heading, velocity and
covariances moved by the tf between the frames (test/ros/local_tracks.test: base_link at
(5, 2) in odom, yaw 90 degrees)."""
import math
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped, Vector3
from ogr3mot.msg import Detection3D, Detection3DArray, Track3DArray

BASE_IN_ODOM = np.array([5.0, 2.0, 0.0])
BASE_YAW = math.pi / 2.0


def yaw_of(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class LocalTracks(unittest.TestCase):
    def test_local_tracks_are_the_tracks_in_the_output_frame(self) -> None:
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        base = TransformStamped()
        base.header.frame_id, base.child_frame_id = "odom", "base_link"
        base.transform.translation.x, base.transform.translation.y = BASE_IN_ODOM[0], BASE_IN_ODOM[1]
        base.transform.rotation.z, base.transform.rotation.w = math.sin(BASE_YAW / 2), math.cos(BASE_YAW / 2)
        broadcaster.sendTransform(base)
        tracks, local = {}, {}
        rospy.Subscriber("/tracks", Track3DArray, lambda m: tracks.__setitem__(m.header.stamp, m))
        rospy.Subscriber("/local_tracks", Track3DArray, lambda m: local.__setitem__(m.header.stamp, m))
        detections = rospy.Publisher("/detections", Detection3DArray, queue_size=10)
        deadline = time.time() + 30.0
        while detections.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        stamps = []
        for k in range(6):  # a car at 3 m/s along odom's x, heading 0.3 rad
            message = Detection3DArray()
            message.header.stamp = rospy.Time.from_sec(50.0 + 0.5 * k)
            message.header.frame_id = "odom"
            detection = Detection3D(label="car", score=0.9, size=Vector3(4.4, 1.9, 1.6), has_velocity=True)
            detection.pose.position.x, detection.pose.position.y = 12.0 + 1.5 * k, -4.0
            detection.pose.orientation.z, detection.pose.orientation.w = math.sin(0.15), math.cos(0.15)
            detection.velocity = Vector3(3.0, 0.0, 0.0)
            message.detections.append(detection)
            detections.publish(message)
            stamps.append(message.header.stamp)
            end = time.time() + 10.0
            while time.time() < end and not (message.header.stamp in tracks and message.header.stamp in local):
                time.sleep(0.01)
        compared = 0
        rotation_t = np.array([[math.cos(BASE_YAW), math.sin(BASE_YAW), 0.0],
                               [-math.sin(BASE_YAW), math.cos(BASE_YAW), 0.0], [0.0, 0.0, 1.0]])
        for stamp in stamps:
            self.assertIn(stamp, local, "a tracks message without its local_tracks")
            self.assertEqual(local[stamp].header.frame_id, "base_link")
            self.assertEqual([t.id for t in local[stamp].tracks], [t.id for t in tracks[stamp].tracks])
            for fixed, moved in zip(tracks[stamp].tracks, local[stamp].tracks):
                p = np.array([fixed.pose.position.x, fixed.pose.position.y, fixed.pose.position.z])
                expected = rotation_t @ (p - BASE_IN_ODOM)
                got = np.array([moved.pose.position.x, moved.pose.position.y, moved.pose.position.z])
                np.testing.assert_allclose(got, expected, atol=1e-6)
                self.assertAlmostEqual(yaw_of(moved.pose.orientation), yaw_of(fixed.pose.orientation) - BASE_YAW,
                                       places=6)
                v = np.array([fixed.velocity.x, fixed.velocity.y, fixed.velocity.z])
                np.testing.assert_allclose([moved.velocity.x, moved.velocity.y, moved.velocity.z],
                                           rotation_t @ v, atol=1e-6)
                covariance = np.array(fixed.position_covariance).reshape(3, 3)
                np.testing.assert_allclose(np.array(moved.position_covariance).reshape(3, 3),
                                           rotation_t @ covariance @ rotation_t.T, atol=1e-9)
                self.assertEqual((moved.id, moved.label, moved.size), (fixed.id, fixed.label, fixed.size))
                compared += 1
        self.assertGreaterEqual(compared, 4)


if __name__ == "__main__":
    rospy.init_node("local_tracks_check")
    rostest.rosrun("ogr3mot", "local_tracks", LocalTracks)
