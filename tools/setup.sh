#!/usr/bin/env bash
# Installs haif's Debian packages (only those missing) and builds Release into build/.
# Idempotent: a second run installs nothing and rebuilds only what changed.
# Usage: tools/setup.sh [--no-build]
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(
  g++ cmake ninja-build ccache pkg-config
  libtorch-dev libopenblas0-openmp         # without the OpenMP OpenBLAS, torch matmuls run ~60x slower
  libopencv-dev nlohmann-json3-dev libspdlog-dev catch2 libcli11-dev libssl-dev
  gnuplot-nox                              # figures of `haif report`
  pybind11-dev python3-dev python3-numpy python3-torch   # the haif Python module (docs/PYTHON.md)
  python3-venv python3-setuptools python3-wheel python3-mypy   # its pip install and type checks (tests/python)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}" >&2
  as_root=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup: error: need root or sudo to install ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq || echo "setup: apt-get update failed; trying the cached package lists" >&2
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

[[ "${1:-}" == "--no-build" ]] && exit 0

build_dir="$repo_root/build"
if [[ ! -f "$build_dir/build.ninja" ]]; then
  cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build_dir" --parallel "$(nproc)"
