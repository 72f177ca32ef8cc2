#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the viewer need.
# Run as root (CI is root). Safe to run again: apt-get skips what is installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  pocl-opencl-icd ocl-icd-opencl-dev opencl-clhpp-headers opencl-c-headers clinfo
  mesa-opencl-icd libclc-15 oclgrind python3-venv
  libglfw3-dev libepoxy-dev
  googletest libgtest-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libsimdjson-dev libstb-dev
  xvfb xdotool x11-utils
  clang libclang-rt-14-dev libomp-14-dev
  libembree-dev
  gnuplot-nox # docs/make_*_plot.sh
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup-debian: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
