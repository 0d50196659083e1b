"""The package runs from its install space: `catkin_make install`, then the pipeline launched with
only install/setup.bash sourced (files found through $(find ogr3mot))."""
from __future__ import annotations

import os
import socket
import subprocess
import time
from pathlib import Path

from conftest import REPO_ROOT


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def test_pipeline_runs_from_the_install_space() -> None:
    devel = os.environ.get("OGR3MOT_DEVEL")
    assert devel, "OGR3MOT_DEVEL is not set: run the Python tests through scripts/test.sh"
    workspace = Path(devel).parent
    env = {**os.environ, "PATH": "/usr/bin:/bin:" + os.environ.get("PATH", "")}
    install = subprocess.run(["catkin_make", "install", "-j2"], cwd=workspace, env=env,
                             capture_output=True, text=True)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    setup = workspace / "install" / "setup.bash"
    port = free_port()
    # Only the install space: a clean environment without the devel space.
    clean = {"PATH": env["PATH"], "HOME": os.environ.get("HOME", "/tmp"),
             "ROS_MASTER_URI": f"http://localhost:{port}", "ROS_HOME": str(workspace / "ros_home")}
    shell = f"source {setup} && "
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
        assert "4 answers" in check.stdout
    finally:
        for process in (launch, core):
            if process is not None:
                process.terminate()
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()
