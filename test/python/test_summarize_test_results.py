"""The CI summary names every failed case with the start of its message (CI logs keep only the
end of the output) and fails on a missing result file."""
import subprocess
import sys

from conftest import REPO_ROOT

SCRIPT = REPO_ROOT / "scripts" / "summarize_test_results.py"
GTEST_XML = """<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2" failures="1">
  <testsuite name="Pipeline" tests="2" failures="1">
    <testcase name="EndToEnd" classname="Pipeline">
      <failure message="test.cpp:140&#x0A;Value of: ready()&#x0A;  Actual: false&#x0A;Expected: true&#x0A;tail"/>
    </testcase>
    <testcase name="Other" classname="Pipeline"/>
  </testsuite>
</testsuites>
"""


def summarize(results, *expected: str) -> subprocess.CompletedProcess:
    args = [arg for name in expected for arg in ("--expect", name)]
    return subprocess.run([sys.executable, str(SCRIPT), str(results), *args],
                          capture_output=True, text=True, check=False)


def test_a_failed_case_is_named_with_the_start_of_its_message(tmp_path) -> None:
    (tmp_path / "rosunit-pipeline.xml").write_text(GTEST_XML)
    run = summarize(tmp_path)
    assert run.returncode == 1
    assert "rosunit-pipeline: 1 passed, 1 failed, 0 skipped [FAILED]" in run.stdout
    assert "Pipeline.EndToEnd: test.cpp:140 | Value of: ready() | Actual: false | Expected: true\n" in run.stdout
    assert "tail" not in run.stdout
    assert run.stdout.splitlines()[-1] == "ogr3mot tests: 1 passed, 1 failed"


def test_a_missing_result_file_fails(tmp_path) -> None:
    (tmp_path / "gtest-box.xml").write_text(GTEST_XML.replace("<failure", "<skipped").replace(
        'failures="1"', 'failures="0"'))
    run = summarize(tmp_path, "gtest-box", "gtest-kalman")
    assert run.returncode == 1
    assert "gtest-kalman: no result file (the test did not run)" in run.stdout
    assert run.stdout.splitlines()[-1] == "ogr3mot tests: 1 passed, 1 failed, 1 skipped (not allowed)"
