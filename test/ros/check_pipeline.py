#!/usr/bin/python3
"""Publishes a few frames of detections of one car in the fixed frame and waits for the tracker's
answer: exit status 0 when a track of the car comes back. Needs a running master and pipeline
(launch/tracker.launch); used to check an installed package."""
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from ogr3mot.msg import Detection3D, Detection3DArray, Track3DArray


def main() -> int:
    rospy.init_node("check_pipeline", anonymous=True)
    answers = []
    rospy.Subscriber("tracks", Track3DArray, answers.append)
    publisher = rospy.Publisher("detections", Detection3DArray, queue_size=10)
    # The tracker reports its first diagnostics a second after it subscribed. A connection alone
    # does not say the tracker listens: the marker nodelet in the same manager shares it, and the
    # tracker subscribes only once its model is loaded.
    ready = []
    rospy.Subscriber("/diagnostics", DiagnosticArray,
                     lambda m: ready.extend(s for s in m.status if s.name.endswith(": tracker")))
    deadline = time.time() + 60.0
    while not (ready and publisher.get_num_connections()) and time.time() < deadline:
        time.sleep(0.1)
    # Frames in lockstep, each waiting up to 3 s for its answer: the tracker may drop a frame
    # (counted: the newest waiting frame wins, a frame whose transform is late goes), so the check
    # asks for 3 answers of up to 8 frames, not for every frame.
    start = rospy.Time.now()
    for k in range(8):
        message = Detection3DArray()
        message.header.stamp = start + rospy.Duration(0.5 * k)
        message.header.frame_id = "odom"
        detection = Detection3D(label="car", score=0.9)
        detection.pose.position.x = 10.0 + k
        detection.pose.orientation.w = 1.0
        detection.size.x, detection.size.y, detection.size.z = 4.5, 1.9, 1.6
        message.detections.append(detection)
        answered = len(answers)
        publisher.publish(message)
        frame_deadline = min(deadline, time.time() + 3.0)
        while len(answers) == answered and time.time() < frame_deadline:
            time.sleep(0.05)
        if len(answers) >= 3:
            break
    tracked = [t for answer in answers for t in answer.tracks if t.label == "car"]
    print(f"{k + 1} frames, {len(answers)} answers, {len(tracked)} car tracks")
    return 0 if len(answers) >= 3 and tracked else 1


if __name__ == "__main__":
    sys.exit(main())
