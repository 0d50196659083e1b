# Sourced by the scripts that keep a plain CMake build folder under /tmp between runs
# (sanitize.sh, fuzz.sh). A folder configured from another checkout (CI clones the repository
# to a new path on a machine that may keep /tmp) makes CMake refuse to configure; such a folder
# is removed so the build starts clean.
# shellcheck shell=bash
# Usage: prepare_cmake_build_dir BUILD_DIR SOURCE_DIR
prepare_cmake_build_dir() {
  local build="$1" source="$2" cached
  if [ -f "${build}/CMakeCache.txt" ]; then
    cached="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "${build}/CMakeCache.txt")"
    if [ "$cached" != "$source" ]; then
      echo "[build] ${build} was configured for ${cached:-an unknown source}; starting it afresh for ${source}"
      rm -rf "$build"
    fi
  fi
  mkdir -p "$build"
}
