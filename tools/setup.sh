#!/usr/bin/env bash
# Installs the Debian 12 packages herdbench needs, if any is missing.
# Idempotent and quiet: does nothing (and needs no network) when everything
# is present; otherwise runs `apt-get update` once and installs the rest.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libceres-dev libnlopt-cxx-dev coinor-libipopt-dev
  libsundials-dev libboost-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libbenchmark-tools libdlib-dev
  python3 python3-matplotlib python3-pil python3-scipy python3-cvxopt valgrind ffmpeg
  python3-dev pybind11-dev python3-numpy python3-pytest
  clang libclang-rt-14-dev
  parallel slurm-wlm
  libjs-chart.js chromium   # `herdbench history`: its chart, the browser its page is tested in
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
start=$SECONDS
export DEBIAN_FRONTEND=noninteractive
echo "setup: apt-get update" >&2
$sudo apt-get update -qq >/dev/null
echo "setup: apt-get install (a few minutes on a fresh machine)" >&2
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done in $((SECONDS - start)) s" >&2
