#!/usr/bin/env python3
"""rostest node: a soak of the tracker nodelet (docs/reliability.md). Streams ~frames lockstep
frames of ten moving cars through the real pipeline, with a reset service call every 2,500
frames, a time jump back every 5,000, a burst of 600 detections every 1,000, and a frame in a
coordinate frame that tf does not know every 1,000 (a tf gap). Checks at the end: the heap in use
(diagnostics, mallinfo2) grew by at most ~max_heap_growth bytes after frame ~heap_check_after;
received = published + dropped (by reason); no track id is reported again after a reset.
The long run: rostest ogr3mot soak.test frames:=100000"""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3
from ogr3mot.msg import Detection3D, Detection3DArray, Track3DArray
from std_srvs.srv import Trigger

PERIOD = 0.1  # s between frames (10 Hz)


def car(x: float, y: float, score: float = 0.9) -> Detection3D:
    detection = Detection3D(label="car", score=score, size=Vector3(1.8, 4.2, 1.5))
    detection.pose.position.x, detection.pose.position.y, detection.pose.position.z = x, y, 0.8
    detection.pose.orientation.w = 1.0
    return detection


class Soak(unittest.TestCase):
    def setUp(self) -> None:
        self.diagnostics = {}
        self.tracks = None
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.read_diagnostics)
        rospy.Subscriber("/tracks", Track3DArray, self.read_tracks)
        self.publisher = rospy.Publisher("/detections", Detection3DArray, queue_size=1)
        rospy.wait_for_service("/ogr3mot_tracker/reset", timeout=60.0)
        self.reset = rospy.ServiceProxy("/ogr3mot_tracker/reset", Trigger)
        deadline = time.time() + 30.0
        # The tracker's first report with values comes after it has subscribed (the marker nodelet may
        # connect first); diagnostic_updater's placeholder before it has none.
        while (self.publisher.get_num_connections() == 0 or "messages received" not in self.diagnostics) \
                and time.time() < deadline:
            time.sleep(0.05)

    def read_diagnostics(self, message: DiagnosticArray) -> None:
        for status in message.status:
            if status.name.endswith(": tracker"):
                self.diagnostics = {entry.key: entry.value for entry in status.values}
                self.diagnostics["_received_at"] = time.time()

    def read_tracks(self, message: Track3DArray) -> None:
        self.tracks = message

    def fresh_diagnostics(self) -> dict:
        asked = time.time()
        deadline = asked + 5.0
        while self.diagnostics.get("_received_at", 0.0) <= asked + 0.05 and time.time() < deadline:
            time.sleep(0.05)
        return dict(self.diagnostics)

    def frame(self, k: int, stamp: float) -> Detection3DArray:
        message = Detection3DArray()
        message.header.stamp = rospy.Time.from_sec(stamp)
        message.header.frame_id = "odom" if k % 1000 != 500 else "frame_tf_does_not_know"
        t = k * PERIOD
        message.detections = [car(5.0 * n + 8.0 * math.cos(0.05 * t + n), 4.0 * n + 0.5 * t % 40.0)
                              for n in range(10)]
        if k % 1000 == 999:  # a burst
            message.detections += [car(100.0 + (i % 30) * 3.0, (i // 30) * 3.0, 0.5) for i in range(600)]
        return message

    def test_a_long_stream_keeps_the_heap_the_books_and_the_ids(self) -> None:
        frames = rospy.get_param("~frames", 20000)
        check_after = rospy.get_param("~heap_check_after", 5000)
        max_growth = rospy.get_param("~max_heap_growth", 65536)
        ids_before_reset, ids_since_reset = set(), set()
        repeated = []
        stamp = 1000.0
        heap_at_check = None
        for k in range(frames):
            if k > 0 and k % 2500 == 0:
                self.assertTrue(self.reset().success)
                ids_before_reset |= ids_since_reset
                ids_since_reset = set()
            stamp = stamp - 10.0 if k > 0 and k % 5000 == 4000 else stamp + PERIOD
            if k % 5000 == 4000:  # the tracker resets itself on the jump back
                ids_before_reset |= ids_since_reset
                ids_since_reset = set()
            message = self.frame(k, stamp)
            self.tracks = None
            self.publisher.publish(message)
            deadline = time.time() + (0.3 if message.header.frame_id != "odom" else 2.0)
            while time.time() < deadline and (self.tracks is None or self.tracks.header.stamp != message.header.stamp):
                time.sleep(0.0005)
            if self.tracks is not None and self.tracks.header.stamp == message.header.stamp:
                ids = {track.id for track in self.tracks.tracks}
                repeated += sorted(ids & ids_before_reset)
                ids_since_reset |= ids
            if k + 1 == check_after:
                heap_at_check = int(self.fresh_diagnostics()["heap in use (bytes)"])
        time.sleep(0.5)
        final = self.fresh_diagnostics()
        received, published = int(final["messages received"]), int(final["messages published"])
        dropped = int(final["messages dropped"])
        by_reason = sum(int(v) for key, v in final.items() if key.startswith("dropped: "))
        growth = int(final["heap in use (bytes)"]) - heap_at_check
        reasons = {k: v for k, v in final.items() if k.startswith("dropped: ")}
        resets = final.get("tracker resets (time jumped back)")
        rospy.loginfo(f"soak: {frames} frames, received {received}, published {published}, dropped {dropped} "
                      f"({reasons}), heap {heap_at_check} -> {final['heap in use (bytes)']} bytes "
                      f"(growth {growth}), resets {resets}")
        self.assertEqual(received, frames)
        self.assertEqual(received, published + dropped)
        self.assertEqual(dropped, by_reason)
        self.assertGreater(published, frames * 0.95)
        self.assertEqual(repeated, [], "track ids reported again after a reset")
        self.assertLessEqual(growth, max_growth, f"heap grew by {growth} bytes after frame {check_after}")


if __name__ == "__main__":
    rospy.init_node("soak_check")
    rostest.rosrun("ogr3mot", "soak", Soak)
