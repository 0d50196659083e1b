# Sourced by the scripts that run built programs or ROS nodes (run_demo.sh, rviz_screenshot.sh,
# make_regression_bags.sh): builds the workspace if needed (scripts/build_workspace.sh), puts
# Debian's interpreter first on PATH (catkin and the ROS tools need it) and sources the
# workspace's devel space. Sets `workspace`.
# shellcheck shell=bash
workspace="$("$(dirname "${BASH_SOURCE[0]}")/build_workspace.sh" | tail -n 1)"
export PATH=/usr/bin:/bin:$PATH
set +u  # the devel setup reads unset variables
# shellcheck disable=SC1091
source "${workspace}/devel/setup.bash"
set -u
