#!/usr/bin/env bash
# The main job: build, then run build/raycaster with the given arguments
# (none: the window; --headless --output FILE.bmp: an image).
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/build.sh >&2
exec ./build/raycaster "$@"
