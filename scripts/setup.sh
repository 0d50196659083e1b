#!/usr/bin/env bash
# Idempotent set-up of everything ogr3mot needs on Debian 12 (bookworm):
#   1. Debian's own ROS 1 (Noetic-era), PCL, Eigen, OpenCV, GoogleTest, libtorch (CPU) via apt;
#   2. a Python venv (.venv, --system-site-packages so it sees rospy, rosbag and Debian's torch)
#      with the pinned training/evaluation tools and the project's own package, ogr3mot_tools.
# Usage: scripts/setup.sh [--no-apt] [--no-venv] [--with-rviz]
#   --with-rviz also installs RViz (for launch/demo.launch rviz:=true and scripts/rviz_screenshot.sh)
# Environment: OGR3MOT_VENV (default: <repo>/.venv).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv_dir="${OGR3MOT_VENV:-${repo_root}/.venv}"
do_apt=1
do_venv=1
with_rviz=0
for arg in "$@"; do
  case "$arg" in
    --no-apt) do_apt=0 ;;
    --no-venv) do_venv=0 ;;
    --with-rviz) with_rviz=1 ;;
    -h | --help)
      sed -n '2,9p' "${BASH_SOURCE[0]}"
      exit 0
      ;;
    *)
      echo "setup.sh: unknown option '$arg'" >&2
      exit 2
      ;;
  esac
done

# ROS tools and catkin need Debian's interpreter, not a pyenv shim.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

apt_packages=(
  build-essential cmake python3 python3-venv python3-dev python3-yaml
  ros-base-dev ros-base-python-dev rosbash
  python3-rostest python3-rosbag python3-roslaunch python3-rosmaster python3-rospy
  libnodeletlib-dev libnodeletlib-tools pluginlib-dev
  libtf2-ros-dev python3-tf2-ros libtf2-geometry-msgs-dev libtf2-eigen-dev libmessage-filters-dev
  libpcl-conversions-dev libpcl-dev liblz4-dev libeigen3-dev libopencv-dev libcv-bridge-dev
  libgtest-dev googletest libgmock-dev
  libdiagnostic-updater-dev python3-dynamic-reconfigure libdynamic-reconfigure-config-init-mutex-dev
  libvisualization-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-srvs-dev
  libtorch-dev python3-torch pybind11-dev python3-pybind11
  libopenblas0-pthread  # else Debian's torch multiplies with the reference BLAS (measured 3x slower)
  nlohmann-json3-dev libyaml-cpp-dev libssl-dev
  clang-14 libclang-rt-14-dev  # libFuzzer harnesses (scripts/fuzz.sh)
  clang-format-14 clang-tidy-14  # scripts/lint.sh
  xvfb xauth imagemagick
)
[ "$with_rviz" -eq 1 ] && apt_packages+=(rviz)

# Python tools for training and evaluation (pinned: the devkit is tested with these).
pip_packages=(
  "numpy>=1.24,<2"
  "pandas==2.3.3"
  "motmetrics==1.4.0"
  "nuscenes-devkit==1.2.0"
  "tqdm>=4.64"
  "matplotlib>=3.6,<3.10"
  "pytest>=7.2"
  "scipy>=1.10,<1.14"
  "tabulate==0.9.0"
  "ruff==0.8.4"  # scripts/lint.sh
)

log() { echo "[setup] $*"; }

install_apt() {
  local missing=()
  for pkg in "${apt_packages[@]}"; do
    if dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      continue
    fi
    missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "apt: all ${#apt_packages[@]} packages already installed"
    return
  fi
  log "apt: installing ${#missing[@]} missing packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  log "apt: done"
}

install_venv() {
  if [ -x "${venv_dir}/bin/python" ]; then
    log "venv: ${venv_dir} already exists"
  else
    log "venv: creating ${venv_dir} (system site packages: rospy, rosbag, torch 1.13)"
    /usr/bin/python3 -m venv --system-site-packages "${venv_dir}"
  fi
  local stamp="${venv_dir}/.ogr3mot-requirements"
  local wanted
  wanted="$(printf '%s\n' "${pip_packages[@]}")"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$wanted" ]; then
    log "venv: pinned packages already installed"
  else
    log "venv: installing ${pip_packages[*]}"
    "${venv_dir}/bin/python" -m pip install -q --disable-pip-version-check "${pip_packages[@]}"
    # trackeval declares numpy>=2.3, which the devkit cannot use; it runs fine on numpy 1.26.
    "${venv_dir}/bin/python" -m pip install -q --disable-pip-version-check --no-deps "trackeval==1.3.0"
    printf '%s' "$wanted" >"$stamp"
  fi
  # The tools package (setup.py), editable: the venv imports scripts/ogr3mot_tools as it is. Strict
  # mode maps only the package (not every script in scripts/) and is redone on each run, so a new
  # module is picked up by running this script again.
  "${venv_dir}/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps \
    --config-settings editable_mode=strict -e "${repo_root}"
  "${venv_dir}/bin/python" - <<'PY'
import numpy, ogr3mot_tools, torch
print(f"[setup] venv: numpy {numpy.__version__}, torch {torch.__version__}")
PY
}

[ "$do_apt" -eq 1 ] && install_apt
[ "$do_venv" -eq 1 ] && install_venv
log "ready"
