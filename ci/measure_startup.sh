#!/usr/bin/env bash
# Time from launch to the first frame on screen, cold (every cache empty: a new
# POCL_CACHE_DIR and XDG_CACHE_HOME, which holds the program cache and the launch tuning)
# and warm (the same caches again), for the real viewer under Xvfb: the viewer logs "first
# frame after N ms" when it first swaps buffers. VIEWER_FLAGS adds flags (--no-tune keeps
# the background tuning from changing the warm start's program).
# Usage: ci/measure_startup.sh [RAYCASTER] [RUNS]
set -euo pipefail
binary=$(realpath "${1:-build/raycaster}")
runs=${2:-3}
read -r -a VIEWER_ARGS <<<"${VIEWER_FLAGS:-}"
work=$(mktemp -d)
Xvfb -displayfd 3 -nolisten tcp -screen 0 1024x768x24 3>"$work/display" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
until [[ -s $work/display ]]; do sleep 0.05; done
export DISPLAY=":$(head -n1 "$work/display")"

first_frame() { # CACHE_DIR: prints the viewer's first-frame line
    "$binary" "${VIEWER_ARGS[@]}" 2>"$work/log" >/dev/null &
    local pid=$!
    until grep -q "first frame" "$work/log" 2>/dev/null; do
        kill -0 "$pid" 2>/dev/null || { cat "$work/log" >&2; return 1; }
        sleep 0.05
    done
    xdotool search --name "^raycaster" key Escape >/dev/null 2>&1 || kill "$pid" 2>/dev/null || true
    wait "$pid" || true
    grep -o "first frame after [0-9]* ms" "$work/log"
}

for ((i = 1; i <= runs; ++i)); do
    export POCL_CACHE_DIR="$work/cache-$i" XDG_CACHE_HOME="$work/xdg-$i"
    echo "cold: $(first_frame)"
    echo "warm: $(first_frame)"
done
