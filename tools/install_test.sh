#!/usr/bin/env bash
# Installs the Release build's libraries into a temporary prefix, then
# configures, builds and runs a project outside the tree that uses them
# through find_package(herdbench CONFIG REQUIRED) (tests/install/consumer):
# it registers its own backend, solves a planted root through RootSolver with
# two built-in backends and its own, and runs the installed conformance
# cases on its backend; it also compiles every installed header together
# (no installed header needs one that is not installed). Run by .ci/run.
#
# Usage: tools/install_test.sh   (builds the release preset if needed)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
# Only what is installed: the libraries (and the conformance cases).
cmake --build --preset release -- -j"$(nproc)" herdbench_models \
  herdbench_solvers herdbench_control herdbench_text herdbench_sim \
  herdbench_conformance >/dev/null

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install build/release --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/herdbench/solvers/root_solver.h"
test -f "$work/prefix/include/herdbench/tests/solvers/conformance/conformance.h"
# Internal headers stay out of the package.
for internal in solvers/small_dense_kernels.h sim/scenario/yaml_document.h; do
  if [ -e "$work/prefix/include/herdbench/$internal" ]; then
    echo "install test: FAILED: internal header $internal was installed" >&2
    exit 1
  fi
done
test -f "$work/prefix/lib/cmake/herdbench/herdbenchConfig.cmake" ||
  test -f "$work/prefix/lib/$(gcc -print-multiarch)/cmake/herdbench/herdbenchConfig.cmake"

cmake -S tests/install/consumer -B "$work/consumer" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/planted_root"
"$work/consumer/consumer_conformance" --gtest_brief=1
echo "install test: passed (consumer built against the installed package)"
