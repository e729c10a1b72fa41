#!/usr/bin/env bash
# The main job: set up, build Release, run `herdbench run` (every paper
# scenario with both designs; outputs in out/run/, a summary table on stdout).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
tools/build.sh release  # a progress line; errors always shown
exec build/release/apps/herdbench run "$@"
