"""The package runs from its install space: `catkin_make install`, then the pipeline launched with
only install/setup.bash sourced (files found through $(find ogr3mot))."""
from __future__ import annotations

import os
import re
import socket
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
from conftest import REPO_ROOT


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@dataclass
class InstallSpace:
    workspace: Path
    clean: dict   # an environment with only the install space: no devel space
    shell: str    # prefix that sources install/setup.bash


@pytest.fixture(scope="module")
def installed() -> InstallSpace:
    devel = os.environ.get("OGR3MOT_DEVEL")
    assert devel, "OGR3MOT_DEVEL is not set: run the Python tests through scripts/test.sh"
    workspace = Path(devel).parent
    # catkin_make takes its workspace from $PWD, which cwd= alone does not change.
    env = {**os.environ, "PATH": "/usr/bin:/bin:" + os.environ.get("PATH", ""), "PWD": str(workspace)}
    install = subprocess.run(["catkin_make", "install", "-j2"], cwd=workspace, env=env,
                             capture_output=True, text=True)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    clean = {"PATH": env["PATH"], "HOME": os.environ.get("HOME", "/tmp"),
             "ROS_MASTER_URI": f"http://localhost:{free_port()}", "ROS_HOME": str(workspace / "ros_home")}
    return InstallSpace(workspace, clean, f"source {workspace / 'install' / 'setup.bash'} && ")


def test_pipeline_runs_from_the_install_space(installed) -> None:
    workspace, clean, shell = installed.workspace, installed.clean, installed.shell
    port = int(clean["ROS_MASTER_URI"].rsplit(":", 1)[1])
    found = subprocess.run(["bash", "-c", shell + "rospack find ogr3mot"], env=clean,
                           capture_output=True, text=True)
    assert found.stdout.strip() == str(workspace / "install" / "share" / "ogr3mot")
    core = subprocess.Popen(["bash", "-c", shell + f"exec roscore -p {port}"], env=clean,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    launch = None
    try:
        time.sleep(3)
        launch = subprocess.Popen(["bash", "-c", shell + "exec roslaunch ogr3mot tracker.launch"],
                                  env=clean, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        check = subprocess.run(["bash", "-c", shell + f"python3 {REPO_ROOT / 'test/ros/check_pipeline.py'}"],
                               env=clean, capture_output=True, text=True, timeout=90)
        assert check.returncode == 0, check.stdout + check.stderr
        answers, car_tracks = map(int, re.search(r"(\d+) answers, (\d+) car tracks", check.stdout).groups())
        assert answers >= 3 and car_tracks > 0, check.stdout
    finally:
        for process in (launch, core):
            if process is not None:
                process.terminate()
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()


def test_user_scripts_and_the_bag_regression_check_run_from_the_install_space(installed) -> None:
    share, clean, shell = installed.workspace / "install" / "share" / "ogr3mot", installed.clean, installed.shell
    for script in ("make_bag.py", "play_sequence.py", "track_bag.py"):
        run = subprocess.run(["bash", "-c", shell + f"rosrun ogr3mot {script} --help"], env=clean,
                             capture_output=True, text=True, timeout=60)
        assert run.returncode == 0 and "usage" in run.stdout, script + run.stdout + run.stderr
    # The shipped bag through the installed pipeline, thresholds of bag_regression_heuristic.test.
    regression = subprocess.run(
        ["bash", "-c", shell + f"rostest ogr3mot bag_regression.test bag:={REPO_ROOT / 'test/data/synthetic_2hz.bag'} "
         f"classifier:=heuristic config:={share / 'config/tracker_synthetic.yaml'} "
         "min_mota:=0.68 max_id_switches:=19 test_name:=bag_regression_installed"],
        env=clean, capture_output=True, text=True, timeout=300)
    assert regression.returncode == 0, regression.stdout[-3000:] + regression.stderr[-3000:]
