#!/usr/bin/env bash
# Installs the Release build's libraries into a temporary prefix, then
# configures, builds and runs a project outside the tree that uses them
# through find_package(herdbench CONFIG REQUIRED) (tests/install/consumer):
# it solves a planted root with two backends. Run by .ci/run.
#
# Usage: tools/install_test.sh   (builds the release preset if needed)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
cmake --build --preset release -- -j"$(nproc)" >/dev/null

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install build/release --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/herdbench/solvers/root_solver.h"
test -f "$work/prefix/lib/cmake/herdbench/herdbenchConfig.cmake" ||
  test -f "$work/prefix/lib/$(gcc -print-multiarch)/cmake/herdbench/herdbenchConfig.cmake"

cmake -S tests/install/consumer -B "$work/consumer" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/planted_root"
echo "install test: passed (consumer built against the installed package)"
