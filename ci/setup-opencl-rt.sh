#!/usr/bin/env bash
# Installs Intel's OpenCL CPU runtime (PyPI opencl-rt, which brings tbb) into the
# project's own virtual environment, .venv. Nothing is registered system-wide: CMake
# writes an ICD file for it under build/opencl-vendors/intel, and only the tests named
# intel.* point OCL_ICD_VENDORS there. Safe to run again: it skips what is installed.
# Under CI=true a failed download fails; elsewhere it is a note and the intel.* tests
# are simply not registered.
set -euo pipefail
cd "$(dirname "$0")/.."

readonly venv=.venv
readonly package="opencl-rt==2021.2.0"
readonly library="$venv/lib/libintelocl.so"

if [ -e "$library" ]; then
  echo "setup-opencl-rt: $package already in $venv"
  exit 0
fi
# Debian's python3 (python3-venv), not a pyenv one that may be first on PATH.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
if ! "$python" -m venv "$venv" || ! "$venv/bin/pip" install --quiet --disable-pip-version-check "$package"; then
  if [ "${CI:-}" = "true" ]; then
    echo "setup-opencl-rt: could not install $package into $venv" >&2
    exit 1
  fi
  echo "setup-opencl-rt: note: could not install $package; the intel.* tests are left out" >&2
  exit 0
fi
[ -e "$library" ] || { echo "setup-opencl-rt: $package installed no $library" >&2; exit 1; }
echo "setup-opencl-rt: $package installed in $venv"
