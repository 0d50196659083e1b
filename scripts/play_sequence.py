#!/usr/bin/env python3
"""Plays sequence files as the pipeline's input messages, at real time or faster: per frame the
tf of the ego motion (/tf: odom <- base_link), the detections in the sensor frame (detections)
and the ground truth (ground_truth), stamped with the frame's time (shifted to start now, so a
running tracker sees time move forward). For bags instead, scripts/make_bag.py.

Example (with launch/demo.launch running): scripts/play_sequence.py --rate 4 data/demo/sequences/*.json"""
import argparse
import sys
import time
from pathlib import Path

from ogr3mot_tools.ros_messages import FrameConverter
from ogr3mot_tools.sequence import read_sequence


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sequences", type=Path, nargs="+", help="sequence files, played one after the other")
    parser.add_argument("--rate", type=float, default=1.0, help="playback speed (1 = real time, 4 = 4x faster)")
    parser.add_argument("--no-ground-truth", action="store_true", help="do not publish ground_truth")
    args = parser.parse_args()
    if args.rate <= 0:
        parser.error("--rate must be positive")

    import rospy
    from ogr3mot.msg import Detection3DArray, Track3DArray
    from tf2_msgs.msg import TFMessage

    rospy.init_node("play_sequence", anonymous=True)
    tf = rospy.Publisher("/tf", TFMessage, queue_size=100)
    detections = rospy.Publisher("detections", Detection3DArray, queue_size=10)
    truth = rospy.Publisher("ground_truth", Track3DArray, queue_size=10)
    time.sleep(1.0)  # subscribers connect
    converter = FrameConverter()
    start = rospy.Time.now().to_sec()
    played = 0
    for path in args.sequences:
        frames = read_sequence(path).frames
        if not frames:
            continue
        offset = start - frames[0].timestamp
        wall_start = time.time()
        for frame in frames:
            if rospy.is_shutdown():
                return 1
            due = wall_start + (frame.timestamp + offset - start) / args.rate
            time.sleep(max(0.0, due - time.time()))
            frame.timestamp += offset
            messages = converter.convert(frame)
            tf.publish(messages.tf)
            if not args.no_ground_truth:
                truth.publish(messages.ground_truth)
            detections.publish(messages.detections)
            played += 1
        start = frames[-1].timestamp + 1.0  # the next sequence continues a second later
    print(f"played {played} frames at {args.rate}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
