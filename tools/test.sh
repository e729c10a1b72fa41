#!/usr/bin/env bash
# The whole test suite: set up, build with AddressSanitizer + UBSan and
# -Werror (every backend on), run every CTest test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset asan >/dev/null
cmake --build --preset asan -- -j"$(nproc)"
ctest --preset asan -j"$(nproc)" "$@"
