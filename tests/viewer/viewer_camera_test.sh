#!/usr/bin/env bash
# The camera moves in the real window under Xvfb, driven by xdotool: a left-drag orbit, a
# shift+left-drag and a middle-drag pan, wheel dollies and the arrow and Page keys. After
# them `s` saves a frame that must equal, byte for byte, --headless with the camera, size
# and material the viewer logs; after `r` the saved frame must equal the first one. Also
# prints the viewer's camera-frame statistics (median, kernel plus upload).
# With CAMERA_FLAGS="--move-budget 0.001" every moving frame is a preview: the title must
# lose its "(preview" once the camera rests, with no input (the exact frame follows by
# itself), the log must count the previews, and the saved frames must still be exact.
# Without it the AS4 frame fits the default budget, and no preview may appear.
# Usage: viewer_camera_test.sh RAYCASTER_BINARY (needs Xvfb, xdotool)
set -euo pipefail

readonly STEP_TIMEOUT_S=30
readonly WIDTH=640 HEIGHT=480
readonly DRAG_STEPS=30
readonly STEP_PAUSE_S=0.02
readonly TEST_NAME=viewer_camera_test
# shellcheck source=tests/viewer/xvfb_session.sh
source "$(dirname "$0")/xvfb_session.sh"
xvfb_session_begin "$@"

read -r -a camera_flags <<<"${CAMERA_FLAGS:-}"
previews_expected=false
[[ ${CAMERA_FLAGS:-} == *--move-budget* ]] && previews_expected=true
frames_logged() { viewer_alive && (($(grep -c 'saved at' viewer.log) >= $1)); }
title_lacks() { viewer_alive && [[ $(xdotool getwindowname "$wid" 2>/dev/null) != *"$1"* ]]; }

# drag BUTTON DX DY: from the window's centre, in DRAG_STEPS moves
drag() {
    local button=$1 dx=$2 dy=$3 k
    xdotool mousemove --window "$wid" $((WIDTH / 2)) $((HEIGHT / 2))
    xdotool mousedown "$button"
    for ((k = 1; k <= DRAG_STEPS; ++k)); do
        xdotool mousemove --window "$wid" $((WIDTH / 2 + dx * k / DRAG_STEPS)) \
            $((HEIGHT / 2 + dy * k / DRAG_STEPS))
        sleep "$STEP_PAUSE_S"
    done
    xdotool mouseup "$button"
}

# save N: press s and wait for the N-th saved frame and its log line
save() {
    xdotool key s
    wait_for "saved frame $1" saved "$(printf 'raycaster-%04d.bmp' "$1")"
    wait_for "the log of saved frame $1" frames_logged "$1"
}

start_xvfb "${WIDTH}x${HEIGHT}"
open_viewer " ms " --no-tune --width "$WIDTH" --height "$HEIGHT" "${camera_flags[@]}"
save 1

# ---- every way to move --------------------------------------------------------------------
drag 1 120 -60                        # orbit about the surface under the centre
xdotool keydown shift; drag 1 -40 25; xdotool keyup shift # pan
drag 2 30 -20                         # pan
xdotool mousemove --window "$wid" $((WIDTH / 2)) $((HEIGHT / 2))
xdotool click 4 click 4 click 5       # the wheel: two steps in, one out
xdotool key Up Up Left Prior          # travel
if $previews_expected; then
    wait_for "the exact frame once the camera rests" title_lacks "(preview"
    note "the exact frame followed the previews by itself"
fi
sleep 0.3
save 2
cmp -s raycaster-0001.bmp raycaster-0002.bmp && fail "the camera did not move"

# ---- r: the starting camera ----------------------------------------------------------------
xdotool key r
sleep 0.3
save 3
cmp -s raycaster-0001.bmp raycaster-0003.bmp || fail "after r the frame differs from the first"
note "after r the frame equals the first"

xdotool key Escape
wait_for "the viewer to exit" exited
wait "$viewer_pid" || fail "the viewer exited $?"
viewer_pid=""

# ---- the moved frame again, headless ----------------------------------------------------------
line=$(grep 'saved at' viewer.log | sed -n 2p)
[[ $line =~ --ksm\ ([^ ]+)\ --ksp\ ([^ ]+)\ --width\ ([0-9]+)\ --height\ ([0-9]+)\ --camera\ \'(.*)\'$ ]] ||
    fail "the log's saved line has no camera: $line"
timeout "$STEP_TIMEOUT_S" "$binary" --headless --ksm "${BASH_REMATCH[1]}" --ksp "${BASH_REMATCH[2]}" \
    --width "${BASH_REMATCH[3]}" --height "${BASH_REMATCH[4]}" --camera "${BASH_REMATCH[5]}" \
    --output moved.bmp >/dev/null 2>headless.log || fail "--headless failed: $(cat headless.log)"
cmp -s moved.bmp raycaster-0002.bmp || fail "the moved frame differs from --headless --camera"
note "the moved frame equals --headless --camera ${BASH_REMATCH[5]}"

if $previews_expected; then
    stats=$(grep 'moving previews:' viewer.log) || fail "no previews were shown: $(cat viewer.log)"
else
    ! grep 'moving previews:' viewer.log || fail "a view within the move budget showed previews"
    stats=$(grep 'camera frames:' viewer.log) || fail "no camera-frame statistics: $(cat viewer.log)"
fi
note "${stats#raycaster: }"
note "PASS"
