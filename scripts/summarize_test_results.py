#!/usr/bin/env python3
"""Reads every JUnit XML file under a results folder (GoogleTest, rostest, pytest) and prints one
line per file, each failed case with the first lines of its message (CI logs keep only the end
of the output), and the summary line CI reads:  ogr3mot tests: N passed, M failed
Exits 1 when a test failed, errored or was skipped, or an expected result file is missing."""
from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class FileResult:
    name: str
    passed: int = 0
    failed: int = 0
    skipped: int = 0
    failures: list[str] = field(default_factory=list)  # "case: first lines of the message"


MESSAGE_LINES = 4


def failure_text(case: ET.Element, problem: ET.Element) -> str:
    text = "\n".join(part for part in (problem.get("message", ""), problem.text or "") if part.strip())
    lines = [line.strip() for line in text.splitlines() if line.strip()][:MESSAGE_LINES]
    name = ".".join(part for part in (case.get("classname", ""), case.get("name", "")) if part)
    return f"{name}: " + " | ".join(lines)


def read_results(path: Path) -> FileResult:
    result = FileResult(name=path.stem)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        print(f"  {path}: unreadable result file ({error})")
        result.failed = 1
        return result
    for case in root.iter("testcase"):
        problem = case.find("failure") if case.find("failure") is not None else case.find("error")
        if problem is not None:
            result.failed += 1
            result.failures.append(failure_text(case, problem))
        elif case.find("skipped") is not None:
            result.skipped += 1
        else:
            result.passed += 1
    if path.stem.startswith("rostest-"):
        # rostest's wrapper file repeats the test node's own cases (rosunit-*.xml) as one case:
        # it only counts when it failed (e.g. the test node crashed before writing its results).
        result.passed = 0
        if result.failed == 0:
            return result
    if result.passed + result.failed + result.skipped == 0:
        # A suite-level error (e.g. a test binary that crashed before writing test cases).
        errors = int(root.get("errors", 0)) + int(root.get("failures", 0))
        result.failed = max(errors, 1)
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results_dir", type=Path, help="folder searched recursively for *.xml")
    parser.add_argument("--expect", action="append", default=[],
                        help="a result file stem that must exist (repeatable), e.g. gtest-test_box")
    args = parser.parse_args()

    results = [read_results(p) for p in sorted(args.results_dir.rglob("*.xml"))]
    for r in results:
        status = "ok" if r.failed == 0 and r.skipped == 0 else "FAILED"
        print(f"  {r.name}: {r.passed} passed, {r.failed} failed, {r.skipped} skipped [{status}]")
        for failure in r.failures:
            print(f"      {failure}")
    found = {r.name for r in results}
    missing = [name for name in args.expect if name not in found]
    for name in missing:
        print(f"  {name}: no result file (the test did not run)")

    passed = sum(r.passed for r in results)
    failed = sum(r.failed for r in results) + len(missing)
    skipped = sum(r.skipped for r in results)
    suffix = f", {skipped} skipped (not allowed)" if skipped else ""
    print(f"ogr3mot tests: {passed} passed, {failed} failed{suffix}")
    return 0 if failed == 0 and skipped == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
