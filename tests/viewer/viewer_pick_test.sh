#!/usr/bin/env bash
# Picking the edited sphere in the real window under Xvfb, driven by xdotool: a left click
# without motion on AS4's sphere 3 makes it the edited one (the title says so and shows its
# values) and moves nothing; a right-drag then changes sphere 3 alone, and the saved frame
# equals, byte for byte, --headless with the --edit, values, size and camera the viewer
# logs. A click on sphere 1 makes it the edited one again, and sphere 3 keeps its values.
# Usage: viewer_pick_test.sh RAYCASTER_BINARY (needs Xvfb, xdotool, python3)
set -euo pipefail

readonly STEP_TIMEOUT_S=30
readonly SIZE=512 # AS4's own size, so that the window's pixels are the scene's
readonly TEST_NAME=viewer_pick_test
# shellcheck source=tests/viewer/xvfb_session.sh
source "$(dirname "$0")/xvfb_session.sh"
xvfb_session_begin "$@" python3

frames_logged() { viewer_alive && (($(grep -c 'saved at' viewer.log) >= $1)); }

# save N: press s and wait for the N-th saved frame and its log line
save() {
    xdotool key s
    wait_for "saved frame $1" saved "$(printf 'raycaster-%04d.bmp' "$1")"
    wait_for "the log of saved frame $1" frames_logged "$1"
}

# The window point (y down) over a sphere's centre (x, y, z): its ray from the eye at the
# origin meets the viewport z = -3, which spans [-1, 1] on both axes.
window_point() {
    python3 -c "import sys; x, y, z = map(float, sys.argv[1:]); \
print(round((0.5 + 0.5 * 3 * x / -z) * $SIZE), round((0.5 - 0.5 * 3 * y / -z) * $SIZE))" "$@"
}
read -r sphere1_x sphere1_y < <(window_point -2.5 -1.5 -17)
read -r sphere3_x sphere3_y < <(window_point 1.5 -1.5 -10)

click_at() {
    xdotool mousemove --window "$wid" "$1" "$2"
    sleep 0.2
    xdotool click 1
}

start_xvfb 1024x768
open_viewer "sphere 1: ksm 1.00 ksp 150" --no-tune
save 1

# ---- a click on sphere 3: it is the edited one, and nothing moved ---------------------------
click_at "$sphere3_x" "$sphere3_y"
wait_for "sphere 3 with its own values in the title" title_has "sphere 3: ksm 0.50 ksp 4.00"
grep -q 'editing sphere 3' viewer.log || fail "the log does not say sphere 3 is edited"
save 2
cmp -s raycaster-0001.bmp raycaster-0002.bmp || fail "the click changed the frame"
note "a click on sphere 3 picked it and moved nothing"

# ---- a right-drag changes sphere 3 alone ----------------------------------------------------
xdotool mousemove --window "$wid" 256 256
xdotool mousedown 3
for step in 1 2 3 4 5 6; do
    xdotool mousemove --window "$wid" $((256 - 25 * step)) $((256 - 15 * step))
    sleep 0.05
done
xdotool mouseup 3
sleep 0.3
save 3
# sphere 3, centre (1.5, -1.5, -10) radius 1: at u = 0.725, v = 0.275 of the viewport, its
# silhouette within 0.16 of the width; clear of sphere 1 (0.279, 0.368) and 2 (0.5, 0.74)
result=$(python3 "$viewer_tests/check_frames.py" changed_within raycaster-0001.bmp \
    raycaster-0003.bmp 0.725 0.275 0.16 "sphere 3") || fail "the drag changed more than sphere 3"
note "drag: $result"
line=$(grep 'saved at' viewer.log | sed -n 3p)
[[ $line =~ --edit\ 3\ --ksm\ ([^ ]+)\ --ksp\ ([^ ]+)\ --width\ ([0-9]+)\ --height\ ([0-9]+)\ --camera\ \'(.*)\'$ ]] ||
    fail "the log's third saved line does not edit sphere 3: $line"
dragged_ksm=${BASH_REMATCH[1]} dragged_ksp=${BASH_REMATCH[2]}
edited=(--edit 3 --ksm "$dragged_ksm" --ksp "$dragged_ksp")
timeout "$STEP_TIMEOUT_S" "$binary" --headless "${edited[@]}" --width "${BASH_REMATCH[3]}" \
    --height "${BASH_REMATCH[4]}" --camera "${BASH_REMATCH[5]}" --output edited.bmp \
    >/dev/null 2>headless.log || fail "--headless failed: $(cat headless.log)"
cmp -s edited.bmp raycaster-0003.bmp || fail "the dragged frame differs from --headless ${edited[*]}"
note "the dragged frame equals --headless ${edited[*]}"

# ---- a click on sphere 1: edited again, and sphere 3 keeps the drag's values ----------------
click_at "$sphere1_x" "$sphere1_y"
wait_for "sphere 1 in the title again" title_has "sphere 1: ksm 1.00 ksp 150"
save 4
cmp -s raycaster-0003.bmp raycaster-0004.bmp || fail "picking sphere 1 changed the frame"
grep -qF "and sphere 3 at ksm $dragged_ksm ksp $dragged_ksp, from an earlier drag" viewer.log ||
    fail "the save does not say sphere 3 keeps its values: $(cat viewer.log)"
note "sphere 1 picked again; sphere 3 kept its values"

xdotool key Escape
wait_for "the viewer to exit" exited
wait "$viewer_pid" || fail "the viewer exited $?"
viewer_pid=""
note "PASS"
