#!/usr/bin/env bash
# Installs the dependencies (as root, through ci/setup-debian.sh; Intel's OpenCL runtime
# into .venv, ci/setup-opencl-rt.sh) and builds into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  bash ci/setup-debian.sh
else
  echo "build: not root, skipping package installation (run ci/setup-debian.sh as root once)"
fi
bash ci/setup-opencl-rt.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
