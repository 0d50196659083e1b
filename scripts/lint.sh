#!/usr/bin/env bash
# Format and lint checks of the whole tree: clang-format (the repository's .clang-format, no
# changes allowed) on every tracked C++ file, ruff (ruff.toml) on every Python file. Writes a
# JUnit file for scripts/summarize_test_results.py: one case per tool.
# Usage: scripts/lint.sh RESULTS_DIR
# Environment: OGR3MOT_VENV (the venv with ruff, default .venv).
set -uo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="${1:?usage: lint.sh RESULTS_DIR}"
venv_dir="${OGR3MOT_VENV:-${repo_root}/.venv}"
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
echo "[lint] clang-format: $([ $format_status -eq 0 ] && echo clean || echo FAILED), ruff: $([ $ruff_status -eq 0 ] && echo clean || echo FAILED)"
[ $format_status -eq 0 ] || head -n 30 "${results}/lint-clang-format.log"
[ $ruff_status -eq 0 ] || head -n 30 "${results}/lint-ruff.log"
{
  echo "<testsuites><testsuite name=\"lint\">"
  case_xml clang-format "$format_status" "${results}/lint-clang-format.log"
  case_xml ruff "$ruff_status" "${results}/lint-ruff.log"
  echo "</testsuite></testsuites>"
} >"${results}/lint.xml"
[ $format_status -eq 0 ] && [ $ruff_status -eq 0 ]
