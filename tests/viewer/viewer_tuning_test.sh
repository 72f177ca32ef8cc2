#!/usr/bin/env bash
# The window's launch tuning on first use, as a user meets it (Xvfb, xdotool): with an empty
# cache the window starts raycaster --tune-only in the background at nice 19, stops it while
# a drag renders, takes its choice when it ends (the saved frame still equals --headless's),
# and keeps nothing of a tuning cut short by closing the window. A second start, with the
# choice kept, tunes nothing; nor does --no-tune.
# Usage: viewer_tuning_test.sh RAYCASTER_BINARY        (needs Xvfb, xdotool)
set -euo pipefail

readonly STEP_TIMEOUT_S=20    # any single wait but the tuning's
readonly TUNING_TIMEOUT_S=240 # the whole background tuning, cold caches, sanitizer build
readonly TEST_NAME=viewer_tuning_test
# shellcheck source=tests/viewer/xvfb_session.sh
source "$(dirname "$0")/xvfb_session.sh"
xvfb_session_begin "$@"

logged() { viewer_alive && grep -q -- "$1" "$log"; }
state_of() { sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1; }
nice_of() { sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f17; }
launch_entries() { find "$1/raycaster/launch" -name '*.txt' 2>/dev/null | wc -l; }

# start_viewer CACHE LOG [FLAGS...]: the window, with CACHE as XDG_CACHE_HOME
start_viewer() {
    local cache=$1
    log=$2
    shift 2
    XDG_CACHE_HOME=$cache "$binary" "$@" >"${log%.log}.out" 2>"$log" &
    viewer_pid=$!
    wid=$(timeout "$STEP_TIMEOUT_S" xdotool search --sync --pid "$viewer_pid" --name '^raycaster' |
        head -n1) || fail "no window within ${STEP_TIMEOUT_S}s"
    wait_for "the first frame" title_has " ms "
    timeout "$STEP_TIMEOUT_S" xdotool windowfocus --sync "$wid" || fail "cannot focus the window"
}
quit_viewer() {
    xdotool key q
    wait_for "the viewer to exit" exited
    local status=0
    wait "$viewer_pid" || status=$?
    viewer_pid=""
    [[ $status -eq 0 ]] || fail "the viewer exited $status"
}
tuning_pid() { grep -o 'in the background (process [0-9]*' "$log" | grep -o '[0-9]*$'; }

start_xvfb 1024x768
export POCL_CACHE_DIR=$work/pocl # cold kernels, as on a new machine, shared by every run here

# ---- first use: tuned in the background, paused by a drag, its choice taken ----------------
start_viewer "$work/cache" first.log
wait_for "the background tuning to start" logged "tuning the launch shape in the background"
tuner=$(tuning_pid)
[[ $(nice_of "$tuner") == 19 ]] || fail "the tuning runs at nice $(nice_of "$tuner"), not 19"
xdotool mousemove --window "$wid" 256 256 mousedown 3
stopped=0
for x in 240 220 200 180 160 140 120; do
    xdotool mousemove --window "$wid" "$x" 200
    sleep 0.05
    [[ $(state_of "$tuner") == T ]] && stopped=$((stopped + 1))
done
xdotool mouseup 3
[[ -d /proc/$tuner ]] || fail "the tuning ended before the drag: nothing shows it was paused"
((stopped > 0)) || fail "the tuning was never stopped during the drag"
note "the tuning (process $tuner, nice 19) was stopped in $stopped of 7 drag steps"
wait_seconds_for "$TUNING_TIMEOUT_S" "the background tuning's result" logged "background launch tuning:"
wait_for "the window to take it" logged "now launching\\|keeping "
[[ $(launch_entries "$work/cache") -eq 1 ]] || fail "no launch shape kept"
note "$(grep -o 'chosen [^(]*' first.log)and $(grep -o -e 'now launching.*' -e 'keeping .*' first.log)"
xdotool key s
wait_for "the saved frame" test -s raycaster-0001.bmp
values=$(grep -o -- '--ksm [^ ]* --ksp [^ ]*' first.log | tail -n1)
[[ -n $values ]] || fail "no saved values in the log"
quit_viewer
[[ ! -d /proc/$tuner ]] || fail "the tuning process outlived the window"
# shellcheck disable=SC2086 # two flags and their values
XDG_CACHE_HOME=$work/cache timeout "$STEP_TIMEOUT_S" "$binary" --headless --output ref.bmp $values \
    >/dev/null 2>ref.log || fail "--headless $values failed"
grep -q "(measured by --tune)" ref.log || fail "--headless did not launch as tuned"
cmp -s ref.bmp raycaster-0001.bmp || fail "the tuned window's frame differs from --headless $values"
note "the frame after the switch equals --headless $values"

# ---- a warm start: the choice is kept, nothing is tuned ------------------------------------
start_viewer "$work/cache" warm.log
sleep 1
quit_viewer
! grep -q "in the background" warm.log || fail "a warm start tuned again"
note "a warm start tunes nothing"

# ---- closing the window during a tuning ends it, keeping nothing ---------------------------
POCL_CACHE_DIR=$work/pocl-cut start_viewer "$work/cut" cut.log # cold again: a tuning of seconds
wait_for "the background tuning to start" logged "tuning the launch shape in the background"
tuner=$(tuning_pid)
quit_viewer
[[ ! -d /proc/$tuner ]] || fail "the tuning process outlived the window"
[[ $(launch_entries "$work/cut") -eq 0 ]] || fail "a tuning cut short kept a launch shape"
! grep -q "background launch tuning:" cut.log || fail "the tuning finished before the window closed"
note "closing the window ends the tuning (process $tuner) and keeps nothing"

# ---- --no-tune ----------------------------------------------------------------------------
start_viewer "$work/none" none.log --no-tune
sleep 1
quit_viewer
! grep -q "in the background" none.log || fail "--no-tune tuned"
note "--no-tune tunes nothing"
