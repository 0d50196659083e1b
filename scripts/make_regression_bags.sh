#!/usr/bin/env bash
# Remakes the bags the project ships (both from generated, licence-clean synthetic scenes):
#   test/data/synthetic_2hz.bag  regression bag of bag_regression.test (2 scenes, seeds 5000-5001)
#   data/demo/demo.bag           the README demo's bag (the bundled data/demo/sequences)
# After remaking them, record new thresholds in test/CMakeLists.txt (docs/ros.md says how).
# Usage: scripts/make_regression_bags.sh   (after scripts/setup.sh)
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv_python="${OGR3MOT_VENV:-${repo_root}/.venv}/bin/python"
# shellcheck source=scripts/workspace_env.sh
source "${repo_root}/scripts/workspace_env.sh"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

"$venv_python" "${repo_root}/scripts/generate_synthetic.py" --out "$scratch" --scenes 2 --val 0 --seed 5000 >/dev/null
python3 "${repo_root}/scripts/make_bag.py" --out "${repo_root}/test/data/synthetic_2hz.bag" "$scratch"/sequences/*.json
python3 "${repo_root}/scripts/make_bag.py" --out "${repo_root}/data/demo/demo.bag" "${repo_root}"/data/demo/sequences/*.json
