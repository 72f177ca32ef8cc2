# shellcheck shell=bash
# Sourced by the viewer's Xvfb tests (viewer_*_test.sh): the checks of the binary and the
# tools, a work folder removed on success and kept (its logs printed) on failure, waiting
# with a deadline, and an Xvfb display of its own. Set TEST_NAME and STEP_TIMEOUT_S before
# sourcing, and call xvfb_session_begin "$@" first.

readonly SKIP=77 # ctest's SKIP_RETURN_CODE

fail() { echo "$TEST_NAME: FAIL: $*" >&2; exit 1; }
note() { echo "$TEST_NAME: $*"; }

# xvfb_session_begin RAYCASTER_BINARY TOOL...: sets binary, and viewer_tests (this folder,
# for check_frames.py); skips (77) without a tool; makes the work folder and changes into it.
xvfb_session_begin() {
    [[ $# -ge 1 ]] || { echo "usage: $0 RAYCASTER_BINARY" >&2; exit 2; }
    viewer_tests=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
    binary=$(realpath "$1")
    [[ -x $binary ]] || fail "$binary is not an executable"
    shift
    local tool
    for tool in Xvfb xdotool "$@"; do
        if ! command -v "$tool" >/dev/null; then
            echo "$TEST_NAME: SKIP: $tool is not installed"
            exit "$SKIP"
        fi
    done
    work=$(mktemp -d "${TMPDIR:-/tmp}/$TEST_NAME.XXXXXX")
    xvfb_pid=""
    viewer_pid=""
    trap xvfb_session_end EXIT
    cd "$work" || fail "cannot enter $work"
}

xvfb_session_end() {
    local status=$?
    if [[ -n $viewer_pid ]]; then kill "$viewer_pid" 2>/dev/null || true; fi
    if [[ -n $xvfb_pid ]]; then kill "$xvfb_pid" 2>/dev/null || true; fi
    wait 2>/dev/null || true
    if [[ $status -eq 0 ]]; then
        rm -rf "$work"
    else
        echo "$TEST_NAME: files kept in $work" >&2
        local log
        for log in "$work"/*.log; do
            [[ -f $log ]] && sed "s|^|  $(basename "$log"): |" "$log" >&2
        done
    fi
}

# wait_for DESCRIPTION COMMAND...: retries COMMAND until it succeeds or STEP_TIMEOUT_S pass.
wait_for() {
    wait_seconds_for "$STEP_TIMEOUT_S" "$@"
}

# wait_seconds_for SECONDS DESCRIPTION COMMAND...
wait_seconds_for() {
    local seconds=$1 what=$2
    shift 2
    local deadline=$((SECONDS + seconds))
    until "$@"; do
        ((SECONDS < deadline)) || fail "timed out after ${seconds}s waiting for $what"
        sleep 0.05
    done
}

# The viewer under test, once the caller has set viewer_pid (and wid, its window): whether
# it still runs (failing the test, with its log, if not), its title holds TEXT, a file was
# saved, it has exited.
viewer_alive() {
    kill -0 "$viewer_pid" 2>/dev/null || fail "the viewer died: $(cat viewer.log 2>/dev/null)"
}
title_has() { viewer_alive && [[ $(xdotool getwindowname "$wid" 2>/dev/null) == *"$1"* ]]; }
saved() { viewer_alive && [[ -f $1 ]]; }
exited() { ! kill -0 "$viewer_pid" 2>/dev/null; }

# start_xvfb WIDTHxHEIGHT: a display of that size, exported as DISPLAY.
start_xvfb() {
    Xvfb -displayfd 3 -nolisten tcp -screen 0 "$1x24" 3>display.txt >xvfb.txt 2>&1 &
    xvfb_pid=$!
    wait_for "Xvfb to report its display" test -s display.txt
    DISPLAY=":$(head -n1 display.txt)"
    export DISPLAY
    unset WAYLAND_DISPLAY
}

# open_viewer TITLE_TEXT FLAG...: starts the viewer with FLAGs (stdout to viewer.out, stderr
# to viewer.log), setting viewer_pid and wid; waits for its first frame (TITLE_TEXT in the
# title) and focuses its window.
open_viewer() {
    local title=$1
    shift
    "$binary" "$@" >viewer.out 2>viewer.log &
    viewer_pid=$!
    wid=$(timeout "$STEP_TIMEOUT_S" xdotool search --sync --name '^raycaster' | head -n1) ||
        fail "no window titled raycaster within ${STEP_TIMEOUT_S}s"
    [[ -n $wid ]] || fail "no window titled raycaster"
    wait_for "the first frame ($title in the title)" title_has "$title"
    timeout "$STEP_TIMEOUT_S" xdotool windowfocus --sync "$wid" || fail "cannot focus the window"
}
