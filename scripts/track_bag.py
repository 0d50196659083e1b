#!/usr/bin/env python3
"""Plays a bag of scripts/make_bag.py through the running tracker pipeline (launch/demo.launch or
tracker.launch) frame by frame, then prints how the tracks compare with the bag's ground truth
(frames answered, MOTA, ID switches), the answer latency and the tracker's per-stage times, and
saves the last bird's-eye image of the BevImageNodelet.

Example (with launch/demo.launch running): scripts/track_bag.py --bag test/data/synthetic_regression.bag \\
    --bev-image docs/images/bev_demo.png"""
import argparse
import json
import sys
import time
from pathlib import Path

from ogr3mot_tools.bag_replay import LockstepPlayer, clear_mot, read_bag_frames, summary
from ogr3mot_tools.png import write_image_message


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bag", type=Path, required=True, help="bag with /tf, /detections, /ground_truth")
    parser.add_argument("--bev-image", type=Path, default=None, help="PNG for the last bev_image (BevImageNodelet)")
    parser.add_argument("--json", type=Path, default=None, help="also write the numbers as JSON")
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds to wait for one frame's tracks")
    args = parser.parse_args()

    import rospy
    from sensor_msgs.msg import Image

    rospy.init_node("track_bag", anonymous=True, disable_signals=True)
    last_image = []

    def keep_last(message) -> None:
        last_image[:] = [message]

    rospy.Subscriber("bev_image", Image, keep_last)
    player = LockstepPlayer(answer_timeout_s=args.timeout)
    if not player.wait_for_pipeline():
        print("no tracker pipeline subscribed to detections and /tf (start launch/demo.launch)", file=sys.stderr)
        return 1
    replay = player.play(read_bag_frames(str(args.bag)))
    mot = clear_mot(replay.scored)
    print(summary(replay, mot))
    if args.bev_image:
        deadline = time.time() + 5.0
        while not last_image and time.time() < deadline:
            time.sleep(0.1)
        if last_image:
            args.bev_image.parent.mkdir(parents=True, exist_ok=True)
            write_image_message(args.bev_image, last_image[0])
            print(f"bird's-eye view   {args.bev_image}")
        else:
            print("no bev_image came (is the BevImageNodelet running?)", file=sys.stderr)
    if args.json:
        args.json.write_text(json.dumps({"frames": replay.frames, "answered": replay.answered, "mota": mot.mota,
                                         "id_switches": mot.id_switches, "latencies_s": replay.latencies_s,
                                         "diagnostics": replay.diagnostics}, indent=2))
    return 0 if replay.answered == replay.frames else 1


if __name__ == "__main__":
    sys.exit(main())
