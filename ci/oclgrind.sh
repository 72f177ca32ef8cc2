#!/usr/bin/env bash
# The kernels under Oclgrind's simulated device, with its API, data-race and
# uninitialised-value checks (and its memory check, which is always on), at tiny sizes:
# every lane count, --tiles off and on (render_frame, render_tiles), every --precision
# (float-float: the extended path, kernels/extended_*.cl), a scene of shadows and mirrors
# (kernels/trace.cl; in float-float, its rays from float-float positions),
# the built-in scene at 17x13 and 1x1 and one hard-case scene file; then a drag's record
# and re-shade passes at lanes 1 to 8 (incremental_frames_test's TinyDragsUnderTheSimulator,
# which checks each frame against a full render). Any line Oclgrind prints fails the case;
# so does an image that differs from PoCL's for the same command. PoCL builds the portable
# code for that (RAYCASTER_AVX512=0): its AVX-512 instructions
# (kernels/avx512.cl) round differently in the last bit from the portable steps
# Oclgrind runs, so a byte may differ where both are right.
# Usage: ci/oclgrind.sh [RAYCASTER [INCREMENTAL_FRAMES_TEST]] (default build/raycaster and
# build/tests/incremental_frames_test). Needs oclgrind and
# oclgrind-kernel (Debian package oclgrind); OCLGRIND names another oclgrind binary.
#
# Workaround (Oclgrind 21.10): the kernels are built with -cl-opt-disable: at its default
# optimisation the program has calls to llvm.experimental.noalias.scope.decl, an intrinsic
# it cannot run ("Undefined external function"), so no kernel can be created.
#
# Workaround (Oclgrind 21.10): lanes 16 run without --uninitialized while it has the bug that
# ci/oclgrind/README.md describes: it reports every shufflevector lane whose mask value is
# 11 as uninitialised, and lanes.cl's .lo/.hi folds of a 16-lane mask all take lane 11.
# ci/oclgrind/any16.sim is that fold alone; once Oclgrind stops reporting it, lanes 16 get
# the full set of checks again without a change here.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=$(realpath "${1:-build/raycaster}")
drag_test=$(realpath "${2:-build/tests/incremental_frames_test}") # a drag's three passes
readonly OCLGRIND=${OCLGRIND:-oclgrind}
readonly CHECKS=(--check-api --data-races --uninitialized)
readonly BUILD_OPTIONS=-cl-opt-disable
readonly SIZES=(17x13 1x1)
# Three spheres, one behind the eye. At 33x20 (no multiple of any lane count above 1) its
# 3 x 2 tiles of 16 x 16, the last column and row partial, are four with an empty list (the
# background path of tile_work_item) and two with one sphere; as4's two tiles at 17x13 list
# three and two, the early exit's loop.
readonly SCENE=tests/scenes/parallel_light_and_behind_eye.json
readonly SCENE_SIZE=33x20
# Shadows and mirrors (kernels/trace.cl): the all-spheres kernel, which is all such a scene
# runs, at every lane count, in float and fp64.
readonly TRACED_SCENE=tests/traced_scenes/as4_mirrors.json
readonly TRACED_SIZE=17x13

fail() { echo "oclgrind: FAIL: $*" >&2; exit 1; }
command -v "$OCLGRIND" >/dev/null || fail "no $OCLGRIND (Debian: apt-get install oclgrind)"
oclgrind_kernel=$(dirname "$(command -v "$OCLGRIND")")/oclgrind-kernel
[[ -x $oclgrind_kernel ]] || fail "no oclgrind-kernel beside $OCLGRIND"
[[ -x $binary ]] || fail "no raycaster at $binary"
[[ -x $drag_test ]] || fail "no incremental_frames_test at $drag_test"

work=$(mktemp -d "${TMPDIR:-/tmp}/oclgrind.XXXXXX")
trap 'rm -rf "$work"' EXIT
# A program cache of its own: a binary Oclgrind built without -cl-opt-disable (the key
# cannot see Oclgrind's own --build-options) must never be loaded here.
export XDG_CACHE_HOME="$work/cache"

# Whether Oclgrind still reports the 16-lane fold of kernels/lanes.cl (see above).
reports_any16_fold() {
    local log
    log=$(cd "$root/ci/oclgrind" &&
        "$oclgrind_kernel" --uninitialized --build-options "$BUILD_OPTIONS" any16.sim 2>&1 >/dev/null) ||
        fail "oclgrind-kernel could not run ci/oclgrind/any16.sim: $log"
    grep -q '^Uninitialized value' <<<"$log"
}

failed=()
cases=0
# run_case NAME CHECKS... -- RAYCASTER_OPTIONS...: one command under Oclgrind, then, for
# precise and double, the same command on PoCL (the CPU device), whose image must be the same.
run_case() {
    local name=$1 checks=() status=0
    shift
    while [[ $1 != -- ]]; do checks+=("$1"); shift; done
    shift
    local log="$work/$name.log" image="$work/$name.bmp"
    cases=$((cases + 1))
    "$OCLGRIND" "${checks[@]}" --build-options "$BUILD_OPTIONS" \
        "$binary" --headless "$@" --output "$image" >/dev/null 2>"$log" || status=$?
    # The raycaster's own lines are its device, its lanes, its kernel path and, for a scene
    # beyond float, a note; any other line is Oclgrind's (a diagnostic, an API error, a fatal error).
    local foreign
    foreign=$(grep -v -e '^raycaster: device: ' -e '^raycaster: note: ' -e '^raycaster: lanes: ' \
        -e '^raycaster: kernel path: ' -e '^raycaster: rays per frame: ' -e '^$' \
        "$log" || true)
    if ((status != 0)) || [[ -n $foreign ]]; then
        failed+=("$name")
        echo "oclgrind: FAIL: $name (exit status $status): oclgrind ${checks[*]} --build-options $BUILD_OPTIONS raycaster --headless $*" >&2
        head -n 40 "$log" | sed 's/^/    /' >&2
        return
    fi
    if ! grep -q '^raycaster: device: .*Oclgrind' "$log"; then
        failed+=("$name")
        echo "oclgrind: FAIL: $name did not run on Oclgrind's device: $(head -n 1 "$log")" >&2
        return
    fi
    RAYCASTER_AVX512=0 POCL_CACHE_DIR="$work/pocl-cache" \
        "$binary" --type cpu --headless "$@" --output "$image.pocl.bmp" >/dev/null 2>&1 ||
        { failed+=("$name"); echo "oclgrind: FAIL: $name: PoCL could not run it" >&2; return; }
    cmp -s "$image" "$image.pocl.bmp" ||
        { failed+=("$name"); echo "oclgrind: FAIL: $name: image differs from PoCL's" >&2; return; }
    echo "ok $name"
}

lanes16_checks=("${CHECKS[@]}")
if reports_any16_fold; then
    lanes16_checks=(--check-api --data-races)
    echo "oclgrind: lanes 16 without --uninitialized (Oclgrind reports shuffle mask 11, ci/oclgrind/README.md)"
fi
start=$SECONDS
for lanes in 1 2 4 8 16; do
    checks=("${CHECKS[@]}")
    ((lanes != 16)) || checks=("${lanes16_checks[@]}")
    for tiles in off on; do
        for precision in precise fast double float-float; do
            common=(--lanes "$lanes" --tiles "$tiles" --precision "$precision")
            for size in "${SIZES[@]}"; do
                run_case "as4-$size-lanes$lanes-tiles-$tiles-$precision" "${checks[@]}" -- \
                    "${common[@]}" --width "${size%x*}" --height "${size#*x}"
            done
            run_case "$(basename "$SCENE" .json)-$SCENE_SIZE-lanes$lanes-tiles-$tiles-$precision" \
                "${checks[@]}" -- "${common[@]}" --scene "$root/$SCENE" \
                --width "${SCENE_SIZE%x*}" --height "${SCENE_SIZE#*x}"
        done
    done
    for precision in precise double float-float; do
        run_case "$(basename "$TRACED_SCENE" .json)-$TRACED_SIZE-lanes$lanes-$precision" \
            "${checks[@]}" -- --lanes "$lanes" --precision "$precision" \
            --scene "$root/$TRACED_SCENE" --width "${TRACED_SIZE%x*}" --height "${TRACED_SIZE#*x}"
    done
done
# A drag's frames (render_tile_subset's record and re-shade passes, and a traced program's,
# kernels/traced_drag.cl), which the headless runs above never reach: the test's own lines go to stdout, so anything on stderr is
# Oclgrind's.
cases=$((cases + 1))
drag_log="$work/drag.log"
drag_status=0
"$OCLGRIND" "${CHECKS[@]}" --build-options "$BUILD_OPTIONS" "$drag_test" \
    --gtest_filter=IncrementalFrames.*UnderTheSimulator >"$work/drag.out" 2>"$drag_log" ||
    drag_status=$?
if ((drag_status != 0)) || [[ -s $drag_log ]] || ! grep -q '^\[       OK \]' "$work/drag.out"; then
    failed+=("drag passes")
    echo "oclgrind: FAIL: drag passes (exit status $drag_status): oclgrind ${CHECKS[*]} $drag_test" >&2
    head -n 40 "$drag_log" "$work/drag.out" | sed 's/^/    /' >&2
else
    echo "ok drag passes, lanes 1 to 8, and traced at lanes 1 and 4"
fi

if ((${#failed[@]})); then
    echo "oclgrind: ${#failed[@]} of $cases cases failed:" >&2
    printf '    %s\n' "${failed[@]}" >&2
    exit 1
fi
echo "oclgrind: all $cases cases clean and, for precise and double, equal to PoCL's images ($((SECONDS - start)) s)"
