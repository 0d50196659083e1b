#!/usr/bin/env python3
"""Writes a ROS bag from sequence files (synthetic, KITTI- or nuScenes-derived): per frame the
tf of the ego motion (/tf: odom <- base_link), the detections in the sensor frame (/detections,
ogr3mot/Detection3DArray) and the ground-truth boxes in the fixed frame (/ground_truth,
ogr3mot/Track3DArray, id = instance number). Several sequences follow each other in one bag,
each shifted in time to start 1 s after the previous one ends (a jump back would reset the
tracker).

Example: scripts/make_bag.py --out demo.bag /tmp/synth/sequences/synth-0020.json
Needs rospy/rosbag and the generated messages: source a built workspace's devel/setup.bash."""
import argparse
import sys
from pathlib import Path

from ogr3mot_tools.ros_messages import FIXED_FRAME, SENSOR_FRAME, FrameConverter
from ogr3mot_tools.sequence import read_sequence

GAP_S = 1.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sequences", type=Path, nargs="+", help="sequence files, in the order to play")
    parser.add_argument("--out", type=Path, required=True, help="bag file to write")
    parser.add_argument("--fixed-frame", default=FIXED_FRAME, help="tf parent (the tracking frame)")
    parser.add_argument("--sensor-frame", default=SENSOR_FRAME, help="tf child, the detections' frame")
    parser.add_argument("--frames", type=int, default=0, help="only the first N frames of each sequence (0: all)")
    parser.add_argument("--no-ground-truth", action="store_true", help="leave /ground_truth out")
    args = parser.parse_args()

    import rosbag
    import rospy

    converter = FrameConverter(args.fixed_frame, args.sensor_frame)
    offset, frames_written = None, 0
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with rosbag.Bag(str(args.out), "w", compression=rosbag.Compression.BZ2) as bag:
        end = 0.0
        for path in args.sequences:
            sequence = read_sequence(path)
            frames = sequence.frames[:args.frames] if args.frames else sequence.frames
            if not frames:
                continue
            # Each sequence starts GAP_S after the previous one; the first at t = 1 s.
            offset = (end + GAP_S) - frames[0].timestamp
            for frame in frames:
                frame.timestamp += offset
                messages = converter.convert(frame)
                stamp = rospy.Time.from_sec(frame.timestamp)
                bag.write("/tf", messages.tf, stamp)
                bag.write("/detections", messages.detections, stamp)
                if not args.no_ground_truth:
                    bag.write("/ground_truth", messages.ground_truth, stamp)
                frames_written += 1
            end = frames[-1].timestamp
    print(f"wrote {args.out}: {frames_written} frames of {len(args.sequences)} sequence(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
