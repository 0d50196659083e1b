#!/usr/bin/env bash
# Creates (or reuses) a catkin workspace whose src/ogr3mot links to this repository.
# Usage: scripts/make_workspace.sh <workspace-dir>
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
workspace="${1:?usage: make_workspace.sh <workspace-dir>}"
mkdir -p "${workspace}/src"
link="${workspace}/src/ogr3mot"
if [ -L "$link" ] && [ "$(readlink -f "$link")" = "$repo_root" ]; then
  echo "[workspace] ${workspace} already links ${repo_root}"
else
  rm -rf "$link"
  ln -s "$repo_root" "$link"
  echo "[workspace] ${workspace}/src/ogr3mot -> ${repo_root}"
fi
[ -f "${workspace}/src/CMakeLists.txt" ] ||
  ln -s /usr/share/catkin/cmake/toplevel.cmake "${workspace}/src/CMakeLists.txt"
