#!/usr/bin/env bash
# Memory growth over many frames (not run in CI: it takes too long). Compares the headless
# renderer's peak RSS/heap over 1k, 10k and 100k frames, and samples the viewer's VmRSS
# (under Xvfb, fed 10,000 right-drag moves by xdotool) after every 500 moves, so a
# per-frame leak shows as a rising column instead of a plateau.
# Usage: ci/memory_growth.sh [RAYCASTER_BINARY]     (default build/raycaster)
set -euo pipefail
readonly BINARY=$(realpath "${1:-build/raycaster}")
readonly FRAMES=10000
readonly SIDE=64
readonly DRAG_BATCH=500    # pointer moves per xdotool call while dragging
readonly DRAG_BATCHES=20   # 20 x 500 = 10,000 drag events
readonly DISPLAY_NUMBER=:93

rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }
hwm_kb() { awk '/^VmHWM:/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }

work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

# ---- headless: peak RSS and (with heaptrack) peak heap for 1k, 10k and 100k frames ------
# 10,000 64x64 frames pass too quickly to sample RSS meaningfully, so the runs
# are compared instead: a per-frame leak would make the longer runs' peaks larger.
headless() {
    local frames=$1
    /usr/bin/time -f "headless --frames $frames: peak RSS %M kB, %e s" \
        "$BINARY" --headless --width "$SIDE" --height "$SIDE" --frames "$frames" \
        --output "$work/h.bmp" 2>&1 >/dev/null | tail -n1
    if command -v heaptrack >/dev/null; then
        heaptrack -o "$work/ht-$frames" "$BINARY" --headless --width "$SIDE" --height "$SIDE" \
            --frames "$frames" --output "$work/h.bmp" >/dev/null 2>&1
        heaptrack_print -f "$work/ht-$frames.zst" 2>/dev/null |
            grep -E '^(calls to allocation|peak heap memory|total memory leaked)' |
            sed "s/^/  heaptrack --frames $frames: /"
    fi
}
for frames in 1000 "$FRAMES" $((FRAMES * 10)); do headless "$frames"; done

# ---- viewer: 10,000 drag events, RSS after each batch ------------------------------------
command -v Xvfb >/dev/null && command -v xdotool >/dev/null || { echo "no Xvfb/xdotool"; exit 0; }
Xvfb "$DISPLAY_NUMBER" -screen 0 1024x768x24 >/dev/null 2>&1 &
export DISPLAY=$DISPLAY_NUMBER
sleep 1
"$BINARY" --width 256 --height 256 >"$work/v.log" 2>&1 &
viewer=$!
wid=$(timeout 30 xdotool search --sync --name '^raycaster' | head -n1)
timeout 20 xdotool windowfocus --sync "$wid"
sleep 1
xdotool mousemove --window "$wid" 128 128 mousedown 3
line="viewer RSS (kB) after each $DRAG_BATCH drag moves:"
for ((b = 0; b < DRAG_BATCHES; ++b)); do
    moves=()
    for ((i = 0; i < DRAG_BATCH; ++i)); do
        moves+=(mousemove --window "$wid" $((64 + (i % 128))) $((64 + (b * 7 + i) % 128)) sleep 0.002)
    done
    xdotool "${moves[@]}"
    line+=" $(rss_kb "$viewer")"
done
xdotool mouseup 3
echo "$line"
echo "viewer peak RSS (VmHWM): $(hwm_kb "$viewer") kB"
xdotool key Escape
wait "$viewer" || true
grep -E 'drag-to-frame|frames' "$work/v.log" || true
