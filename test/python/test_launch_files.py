"""The launch files are the parameters' documentation: every argument of tracker.launch and
tracker_node.launch has a default and a doc (`roslaunch --ros-args` shows no undocumented or
required one), both take the same arguments, and every private parameter the tracker reads
(nodelets/tracker_ros.cpp) is set from an argument of the same name."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ElementTree

import pytest
from conftest import REPO_ROOT

LAUNCH = REPO_ROOT / "launch"
# pnh.param("name", ...) / pnh_.param<std::string>("name", ...): the nodelet's private parameters.
PARAMETER = re.compile(r'pnh_?\.param(?:<[^>]*>)?\("([a-z_]+)"')
# Launch names that differ from the parameter they set.
ARGUMENT_OF = {"config_file": "config", "model_path": "model"}


def arguments(name: str) -> dict[str, ElementTree.Element]:
    return {a.get("name"): a for a in ElementTree.parse(LAUNCH / name).getroot().iter("arg")}


def tracker_parameters(name: str) -> dict[str, str]:
    root = ElementTree.parse(LAUNCH / name).getroot()
    node = next(n for n in root.iter("node") if n.get("name") == "ogr3mot_tracker")
    return {p.get("name"): p.get("value") for p in node.iter("param")}


@pytest.mark.parametrize("name", ["tracker.launch", "tracker_node.launch"])
def test_every_argument_has_a_default_and_a_doc(name) -> None:
    for argument, element in arguments(name).items():
        assert element.get("default") is not None, f"{name}: '{argument}' is required"
        assert element.get("doc"), f"{name}: '{argument}' has no doc"


def test_both_tracker_launch_files_take_the_same_arguments() -> None:
    manager_only = {"manager", "start_manager", "markers"}
    assert set(arguments("tracker.launch")) - manager_only == set(arguments("tracker_node.launch"))


@pytest.mark.parametrize("name", ["tracker.launch", "tracker_node.launch"])
def test_every_tracker_parameter_comes_from_an_argument(name) -> None:
    read = set(PARAMETER.findall((REPO_ROOT / "nodelets" / "tracker_ros.cpp").read_text()))
    assert {"fixed_frame", "tf_timeout", "deadline"} <= read  # the pattern finds them
    parameters = tracker_parameters(name)
    for parameter in sorted(read):
        assert parameter in parameters, f"{name} does not set ~{parameter}"
        argument = ARGUMENT_OF.get(parameter, parameter)
        assert argument in arguments(name), f"{name} has no argument for ~{parameter}"
        assert f"$(arg {argument})" in parameters[parameter], f"~{parameter} is not set from '{argument}'"
