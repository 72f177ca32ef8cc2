#!/usr/bin/env bash
# A long right-drag in a 3840x2160 window under Xvfb: the drag redraws only sphere 1's tiles,
# yet the frame that `s` saves afterwards must equal, byte for byte, a full --headless render
# at the exact values the viewer logs. Also prints the viewer's drag-frame statistics
# (median and 99th percentile, kernel plus upload), which it must report.
# DRAG_TUNING=background: an empty cache folder and no --no-tune, so the window tunes in the
# background during the drag (to measure what that costs the drag's frames).
# Usage: [DRAG_WIDTH=W DRAG_HEIGHT=H DRAG_FLAGS=... DRAG_TUNING=background] viewer_drag_4k_test.sh RAYCASTER_BINARY (needs Xvfb, xdotool)
set -euo pipefail

readonly STEP_TIMEOUT_S=30
readonly WIDTH=${DRAG_WIDTH:-3840} HEIGHT=${DRAG_HEIGHT:-2160} # the window (and screen) size
readonly DRAG_STEPS=120    # pointer moves, about 3 s of dragging
readonly STEP_PAUSE_S=0.025
readonly TEST_NAME=viewer_drag_4k_test
# shellcheck source=tests/viewer/xvfb_session.sh
source "$(dirname "$0")/xvfb_session.sh"
xvfb_session_begin "$@"


start_xvfb "${WIDTH}x${HEIGHT}"

# e.g. --tiles off: every frame rendered whole; --scene FILE: another scene (both runs)
read -r -a extra_flags <<<"${DRAG_FLAGS:-}"
# --no-tune: the drag's frames are timed, and a background tuning at 4K would share the cores
# between them (viewer_tuning_test.sh tests the tuning).
tune_flags=(--no-tune)
if [[ ${DRAG_TUNING:-} == background ]]; then
    tune_flags=()
    export XDG_CACHE_HOME=$work/cache
fi
"$binary" "${tune_flags[@]}" --width "$WIDTH" --height "$HEIGHT" "${extra_flags[@]}" >viewer.out 2>viewer.log &
viewer_pid=$!
wid=$(timeout "$STEP_TIMEOUT_S" xdotool search --sync --name '^raycaster' | head -n1) ||
    fail "no window"
wait_for "the first frame" title_has " ms "
timeout "$STEP_TIMEOUT_S" xdotool windowfocus --sync "$wid" || fail "cannot focus the window"

# ---- drag: sweep the pointer back and forth across the window, ending off-centre --------
xdotool mousemove --window "$wid" $((WIDTH / 2)) $((HEIGHT / 2))
xdotool mousedown 3
for ((k = 0; k < DRAG_STEPS; ++k)); do
    phase=$((k % 40))
    ((phase < 20)) && offset=$((phase * WIDTH / 64)) || offset=$(((40 - phase) * WIDTH / 64))
    xdotool mousemove --window "$wid" $((WIDTH / 2 - offset)) $((HEIGHT / 2 - offset / 3))
    sleep "$STEP_PAUSE_S"
done
xdotool mousemove --window "$wid" $((WIDTH / 2 - WIDTH / 5)) $((HEIGHT / 2 - HEIGHT / 7))
sleep 0.5
xdotool mouseup 3
sleep 0.3
xdotool key s
wait_for "the saved frame" saved raycaster-0001.bmp
xdotool key Escape
wait_for "the viewer to exit" exited
wait "$viewer_pid" || fail "the viewer exited $?"
viewer_pid=""

values=$(grep -o -- '--ksm [^ ]* --ksp [^ ]*' viewer.log | tail -n1)
[[ -n $values ]] || fail "the log has no saved values: $(cat viewer.log)"
# shellcheck disable=SC2086 # two flags and their values
timeout "$STEP_TIMEOUT_S" "$binary" --headless --width "$WIDTH" --height "$HEIGHT" "${extra_flags[@]}" $values \
    --output full.bmp >/dev/null 2>headless.log || fail "--headless failed: $(cat headless.log)"
cmp -s full.bmp raycaster-0001.bmp || fail "the dragged 4K frame differs from a full render at $values"
note "the dragged frame equals --headless $values"

stats=$(grep 'drag frames:' viewer.log) || fail "no drag-frame statistics: $(cat viewer.log)"
note "${stats#raycaster: }"
grep -e "in the background" -e "background launch" -e "now launching" -e "keeping " viewer.log | sed "s/^raycaster: /viewer_drag_4k_test: /" || true
note "PASS"
