#!/usr/bin/env bash
# Format and lint checks of the whole tree: clang-format (the repository's .clang-format, no
# changes allowed) on every tracked C++ file, ruff (ruff.toml) on every Python file, clang-tidy
# (.clang-tidy: bugs and needless copies) on the ROS-free core and CLI, compiled as a plain-CMake
# build configures them. Writes a JUnit file for scripts/summarize_test_results.py: one case per
# tool.
# Usage: scripts/lint.sh RESULTS_DIR
# Environment: OGR3MOT_VENV (the venv with ruff, default .venv), OGR3MOT_TIDY_BUILD (the
# configure-only build folder for clang-tidy's compile database, default
# /tmp/ogr3mot_tidy-<uid>), OGR3MOT_JOBS (2).
set -uo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: lint.sh RESULTS_DIR}"
venv_dir="${OGR3MOT_VENV:-${repo_root}/.venv}"
tidy_build="${OGR3MOT_TIDY_BUILD:-/tmp/ogr3mot_tidy-$(id -u)}"
jobs="${OGR3MOT_JOBS:-2}"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
# shellcheck source=scripts/cmake_build_dir.sh
source "${repo_root}/scripts/cmake_build_dir.sh"
cd "$repo_root"
mkdir -p "$results"

case_xml() {  # name, status (0 = pass), output file
  local failure=""
  [ "$2" -eq 0 ] || failure="<failure message=\"$1 found problems\"/>"
  echo "<testcase name=\"$1\">${failure}<system-out><![CDATA[$(head -c 20000 "$3")]]></system-out></testcase>"
}

git ls-files '*.cpp' '*.h' | xargs clang-format-14 --dry-run -Werror >"${results}/lint-clang-format.log" 2>&1
format_status=$?
"${venv_dir}/bin/ruff" check scripts test >"${results}/lint-ruff.log" 2>&1
ruff_status=$?
# The core and the CLI only (no ROS, torch, OpenCV or pybind11): configured, not built.
prepare_cmake_build_dir "$tidy_build" "$repo_root"
if cmake -S "$repo_root" -B "$tidy_build" -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_WITH_TORCH=OFF \
     -DOGR3MOT_WITH_BEV=OFF -DOGR3MOT_WITH_PYTHON=OFF -DBUILD_TESTING=OFF \
     -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >"${results}/lint-clang-tidy.log" 2>&1; then
  run-clang-tidy-14 -quiet -j "$jobs" -p "$tidy_build" "${repo_root}/src/" >>"${results}/lint-clang-tidy.log" 2>&1
  tidy_status=$?
else
  tidy_status=1
fi
status_word() { [ "$1" -eq 0 ] && echo clean || echo FAILED; }
echo "[lint] clang-format: $(status_word $format_status), ruff: $(status_word $ruff_status)," \
  "clang-tidy: $(status_word $tidy_status)"
[ $format_status -eq 0 ] || head -n 30 "${results}/lint-clang-format.log"
[ $ruff_status -eq 0 ] || head -n 30 "${results}/lint-ruff.log"
[ $tidy_status -eq 0 ] || grep -A3 -E "(warning|error):" "${results}/lint-clang-tidy.log" | head -n 40
{
  echo "<testsuites><testsuite name=\"lint\">"
  case_xml clang-format "$format_status" "${results}/lint-clang-format.log"
  case_xml ruff "$ruff_status" "${results}/lint-ruff.log"
  case_xml clang-tidy "$tidy_status" "${results}/lint-clang-tidy.log"
  echo "</testsuite></testsuites>"
} >"${results}/lint.xml"
[ $format_status -eq 0 ] && [ $ruff_status -eq 0 ] && [ $tidy_status -eq 0 ]
