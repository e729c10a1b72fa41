#!/usr/bin/env bash
# The whole test suite: set up, build with AddressSanitizer + UBSan and
# -Werror (every backend on), run every CTest test; then the Python
# module's tests (pytest) against the Release build, since Debian's
# interpreter is not instrumented (the asan preset leaves the module out;
# docs/python.md). Arguments go to both ctest runs (e.g. -R PATTERN).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset asan >/dev/null
tools/build.sh asan  # a progress line; errors always shown
ctest --preset asan -j"$(nproc)" "$@"
cmake --preset release >/dev/null
tools/build.sh release herdbench herdbench_python
ctest --preset release -L python -j"$(nproc)" "$@"
