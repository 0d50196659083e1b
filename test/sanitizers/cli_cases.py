#!/usr/bin/env python3
"""Runs the offline CLI on good and bad input under the sanitizers (scripts/sanitize.sh): each
case must end with its expected exit status, a clear message where it fails, and no sanitizer
report. Writes one JUnit file."""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from xml.sax.saxutils import escape

from ogr3mot_tools.sequence import sequence_to_json
from ogr3mot_tools.synthetic import SceneConfig, generate_scene

REPORTS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:")


def cases(folder: Path) -> list[tuple[str, list[str], int, str]]:
    """(name, arguments after --output, expected status, expected message)."""
    scene = sequence_to_json(generate_scene("scene-s", 11, SceneConfig(duration_s=10.0, objects=20)))
    good = folder / "good.json"
    good.write_text(json.dumps(scene))
    huge = json.loads(json.dumps(scene))
    huge["frames"][3]["detections"][0]["translation"] = [1e308, 0.0, 0.0]
    huge["frames"][4]["detections"][0]["size"] = [1e308, 1.0, 1.0]
    (folder / "huge.json").write_text(json.dumps(huge))
    empty = json.loads(json.dumps(scene))
    for frame in empty["frames"]:
        frame["detections"] = []
    (folder / "empty.json").write_text(json.dumps(empty))
    duplicate = json.loads(json.dumps(scene))
    duplicate["frames"][2]["sample_token"] = duplicate["frames"][1]["sample_token"]
    (folder / "duplicate.json").write_text(json.dumps(duplicate))
    (folder / "truncated.json").write_text(json.dumps(scene)[:5000])
    config = folder / "tracker.yaml"
    config.write_text("classifier: heuristic\n")
    (folder / "wide.yaml").write_text("window_frames: 40\n")
    (folder / "nan.yaml").write_text("updater:\n  node_threshold: .nan\n")
    c = ["--config", str(config)]
    return [
        ("heuristic", c + [str(good)], 0, ""),
        ("oracle", c + ["--classifier", "oracle", str(good)], 0, ""),
        ("huge_values_rejected", c + [str(folder / "huge.json")], 0, ""),
        ("empty_frames", c + [str(folder / "empty.json")], 0, ""),
        ("duplicate_sample_token", c + [str(folder / "duplicate.json")], 1, "appears twice"),
        ("truncated_json", c + [str(folder / "truncated.json")], 1, "not valid JSON"),
        ("missing_file", c + [str(folder / "missing.json")], 1, "no such file"),
        ("window_frames_out_of_range", ["--config", str(folder / "wide.yaml"), str(good)], 1, "within [1, 12]"),
        ("nan_threshold", ["--config", str(folder / "nan.yaml"), str(good)], 1, "'node_threshold' must be within"),
        ("jobs_nan", c + ["--jobs", "nan", str(good)], 2, "--jobs must be a whole number"),
    ]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--binary", type=Path, required=True, help="sanitized ogr3mot_track")
    parser.add_argument("--junit", type=Path, required=True, help="JUnit XML to write")
    args = parser.parse_args()
    failures = 0
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for name, arguments, status, message in cases(folder):
            run = subprocess.run([str(args.binary), "--quiet", "--output", str(folder / f"{name}.out.json"),
                                  *arguments], capture_output=True, text=True, timeout=300)
            problems = []
            if run.returncode != status:
                problems.append(f"exit status {run.returncode}, expected {status}")
            if message and message not in run.stderr:
                problems.append(f"no '{message}' in the error output")
            problems += [f"sanitizer report: {r}" for r in REPORTS if r in run.stderr]
            print(f"[sanitize] cli {name}: {'clean' if not problems else '; '.join(problems)}")
            if problems:
                print(run.stderr[-3000:])
                failures += 1
            failure = f'<failure message="{escape("; ".join(problems), {chr(34): "&quot;"})}"/>' if problems else ""
            rows.append(f'<testcase classname="sanitize_cli" name="{name}">{failure}</testcase>')
    args.junit.write_text(f'<testsuites><testsuite name="sanitize_cli" tests="{len(rows)}" failures="{failures}">'
                          + "".join(rows) + "</testsuite></testsuites>\n")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
