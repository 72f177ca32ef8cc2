#!/usr/bin/env bash
# The viewer in a real X window (Xvfb): the first frame equals --headless's, a right-drag
# changes only sphere 1, s saves numbered BMPs without overwriting, a resize keeps the spheres
# round, Escape exits 0, and no display means exit 1 pointing at --headless.
# Usage: viewer_xvfb_test.sh RAYCASTER_BINARY        (needs Xvfb, xdotool, python3)
set -euo pipefail

readonly STEP_TIMEOUT_S=20  # any single wait; the whole script stays well under its timeout
readonly FRAME_S=0.2        # about a frame, between input steps
readonly SIZE=512           # the window's starting size, the default --width/--height
readonly TEST_NAME=viewer_xvfb_test
# shellcheck source=tests/viewer/xvfb_session.sh
source "$(dirname "$0")/xvfb_session.sh"
xvfb_session_begin "$@" python3


# ---- no display: exit 1 with a message that points at --headless ----------------------
set +e
DISPLAY=:999 WAYLAND_DISPLAY='' timeout "$STEP_TIMEOUT_S" "$binary" >nodisplay.out 2>nodisplay.err
status=$?
set -e
[[ $status -eq 1 ]] || fail "without a display the viewer exited $status, not 1"
grep -q -- '--headless' nodisplay.err ||
    fail "the no-display message lacks --headless: $(cat nodisplay.err)"
note "no display: exit 1, $(grep error nodisplay.err)"

# ---- the reference frame ---------------------------------------------------------------
timeout "$STEP_TIMEOUT_S" "$binary" --headless --output ref.bmp >/dev/null 2>ref.log ||
    fail "--headless failed: $(cat ref.log)"

# ---- a display -------------------------------------------------------------------------
start_xvfb 1024x768

# --no-tune: a background tuning could switch the lane count between a save and the
# --headless run it is compared with (viewer_tuning_test.sh tests the tuning).
open_viewer " ms " --no-tune
sleep "$FRAME_S"

# ---- s saves the first frame, equal to --headless's ------------------------------------
xdotool key s
wait_for "raycaster-0001.bmp" saved raycaster-0001.bmp
cmp -s ref.bmp raycaster-0001.bmp || fail "the first saved frame differs from --headless's"
first_sum=$(cksum <raycaster-0001.bmp)
note "first frame equals --headless output"

# ---- right-drag left and up: ksm 1 -> 0.70, ksp 150 -> 319 -----------------------------
xdotool mousemove --window "$wid" 256 256
sleep "$FRAME_S"
xdotool mousedown 3
sleep "$FRAME_S"
for x in 230 200 170 140 120 100; do
    xdotool mousemove --window "$wid" "$x" $((256 - (256 - x) * 56 / 156))
    sleep 0.05
done
xdotool mousemove --window "$wid" 100 200
sleep 0.3
xdotool mouseup 3
wait_for "the dragged values in the title" title_has "ksm 0.70 ksp 319"
xdotool key s
wait_for "raycaster-0002.bmp" saved raycaster-0002.bmp
[[ $(cksum <raycaster-0001.bmp) == "$first_sum" ]] || fail "raycaster-0001.bmp was overwritten"

check_images() { python3 "$viewer_tests/check_frames.py" "$@"; }
# Sphere 1, centre (-2.5, -1.5, -17) radius 2, seen through the z = -3 viewport [-1, 1]^2:
# centre at u = 0.5 + 0.5 * (-2.5 * 3 / 17), v = 0.5 + 0.5 * (-1.5 * 3 / 17), silhouette
# radius about 0.175 of the width; 0.22 is generous and still clear of sphere 3.
readonly sphere1_disc="0.27941 0.36765 0.22"
# shellcheck disable=SC2086 # the disc's three numbers
result=$(check_images changed_within raycaster-0001.bmp raycaster-0002.bmp $sphere1_disc \
    "sphere 1") || fail "drag check"
note "drag: $result"
# The frames of a drag redraw only sphere 1's tiles; what was saved must still be the whole
# frame a full render gives at the same values (the log has them exactly).
dragged_values=$(grep -o -- '--ksm [^ ]* --ksp [^ ]*' viewer.log | sed -n 2p)
[[ -n $dragged_values ]] || fail "the log lacks the values of the second save: $(cat viewer.log)"
# shellcheck disable=SC2086 # two flags and their values
timeout "$STEP_TIMEOUT_S" "$binary" --headless --output dragged_ref.bmp $dragged_values \
    >/dev/null 2>>ref.log || fail "--headless $dragged_values failed: $(cat ref.log)"
cmp -s dragged_ref.bmp raycaster-0002.bmp ||
    fail "the dragged frame differs from a full render at $dragged_values"
note "dragged frame equals --headless $dragged_values"

# ---- resize to 768x512: rendered at the new size, spheres not stretched -----------------
xdotool mousemove --window "$wid" 100 200 mousedown 3 mousemove --window "$wid" 256 256
sleep "$FRAME_S"
xdotool mouseup 3
wait_for "the values back at the start" title_has "ksm 1.00 ksp 150"
timeout "$STEP_TIMEOUT_S" xdotool windowsize --sync "$wid" $((SIZE * 3 / 2)) "$SIZE" ||
    fail "cannot resize the window"
sleep "$FRAME_S"
xdotool key s
wait_for "raycaster-0003.bmp" saved raycaster-0003.bmp
result=$(check_images widened ref.bmp raycaster-0003.bmp) || fail "resize check"
note "resize: $result"

# ---- Escape quits with status 0 --------------------------------------------------------
xdotool key Escape
wait_for "the viewer to exit after Escape" exited
set +e
wait "$viewer_pid"
status=$?
set -e
viewer_pid=""
[[ $status -eq 0 ]] || fail "the viewer exited $status after Escape"
[[ $(wc -l <viewer.out) -eq 3 ]] || fail "expected three saved paths on stdout: $(cat viewer.out)"
note "$(grep -E 'first frame|drag-to-frame' viewer.log | tr '\n' ';')"
note "PASS"
