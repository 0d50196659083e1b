#!/usr/bin/env python3
"""Writes an animated GIF of bird's-eye views: ogr3mot_bev draws every frame of a sequence file
with its tracking results (the same renderer as the BevImageNodelet), Pillow joins them.
For PNG or MP4, call ogr3mot_bev itself.

Example: scripts/bev_gif.py --sequence data/demo/sequences/synth-0042.json \\
    --results /tmp/ogr3mot_demo-0/results.json --out /tmp/demo.gif"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from ogr3mot_tools.workspace import workspace_binary


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sequence", type=Path, required=True, help="sequence file")
    parser.add_argument("--results", type=Path, default=None, help="nuScenes tracking results JSON")
    parser.add_argument("--out", type=Path, required=True, help="GIF to write")
    parser.add_argument("--fps", type=float, default=4.0, help="frames per second of the GIF")
    parser.add_argument("--size", type=int, default=500, help="image width and height (px)")
    parser.add_argument("--binary", type=Path, default=None, help="ogr3mot_bev (default: the test workspace's)")
    args = parser.parse_args()
    from PIL import Image

    binary = args.binary or workspace_binary("ogr3mot_bev")
    with tempfile.TemporaryDirectory() as folder:
        command = [str(binary), "--sequence", str(args.sequence), "--output", folder, "--size", str(args.size)]
        if args.results:
            command += ["--results", str(args.results)]
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        frames = [Image.open(p).convert("P", palette=Image.ADAPTIVE) for p in sorted(Path(folder).glob("frame-*.png"))]
        if not frames:
            raise SystemExit("ogr3mot_bev drew no frames")
        args.out.parent.mkdir(parents=True, exist_ok=True)
        frames[0].save(args.out, save_all=True, append_images=frames[1:], duration=int(1000 / args.fps), loop=0)
    print(f"wrote {args.out} ({len(frames)} frames)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
