#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the host code, the viewer and the
# tests in build-asan/ (Debug at -O1, the level ASan recommends; GCC like the main build),
# then ctest there. At -O1 the tests run faster than at -O0, but the build takes longer,
# and the whole phase gains nothing (docs/experiments.md). Any ASan, LSan
# or UBSan report fails the test that triggered it: UBSan does not recover, ASan aborts.
# Reports that belong to PoCL/LLVM/the ICD loader are suppressed in
# ci/sanitizer-suppressions/, each entry commented; none names our code.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly BUILD=build-asan
readonly SAN_FLAGS="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS="$SAN_FLAGS" -DCMAKE_C_FLAGS="$SAN_FLAGS" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DRAYCASTER_BUILD_BENCH=OFF
cmake --build "$BUILD" -j"$(nproc)"

supp="$PWD/ci/sanitizer-suppressions"
# print_stacktrace: a UBSan report says where, not only what.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=1"
export ASAN_OPTIONS="${ASAN_OPTIONS_EXTRA:-}strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
# PoCL's kernel cache: the one ci/test.sh hands on to the main build's tests, so that
# the kernels compiled here (the same source and options on the same device, whatever
# instruments the host) are not compiled again there; its own where run alone.
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/$BUILD/pocl-cache}"
# Workaround (LeakSanitizer, GCC 12, with Mesa 22.3's Clover loaded): PoCL alone in every
# test process, through the build's own ICD folder: these tests run
# on PoCL only, and the loader would otherwise load every implementation registered in
# /etc/OpenCL/vendors. LeakSanitizer's fast unwinder cannot walk the frames of Mesa's
# Clover on some CPUs (AMD EPYC, Zen 3), so its process-lifetime blocks come out with an
# unknown caller that no suppression can name, and every kernel test fails at exit.
# Loading only PoCL keeps the fast unwinder: fast_unwind_on_malloc=0 with every ICD
# loaded passes too, but takes far longer (docs/experiments.md). Tests that
# register other implementations set OCL_ICD_VENDORS themselves.
# tests/sanitizer_leak_canary.cpp checks a leak of ours is still reported.
pocl_only="$PWD/$BUILD/opencl-vendors/pocl"
[ -d "$pocl_only" ] || { echo "sanitize: CMake registered no PoCL ICD in $pocl_only" >&2; exit 1; }
export OCL_ICD_VENDORS="$pocl_only"
cd "$BUILD"
# No test is excluded: with the kernels cached per build the ASan suite stays short, the
# 1920x1080 kernel tests included (docs/performance.md, *CI time*).
# Workaround (LeakSanitizer, GCC 12): its own stop-the-world tracer sometimes segfaults at
# process exit after a test has passed ("Tracer caught signal 11 ... LeakSanitizer has
# encountered a fatal error": google/sanitizers#1353). Only when that signature
# is in the log are the failed tests run once more, and they must pass then; any other
# failure fails at once. One test's process crashes the tracer every time (its log shows a
# dynamic-TLS range of the main thread, 0x83a to 0x8000193c, that is no memory:
# HardCaseConditioning.HeadlessJudgesSphereOneByTheExponentItRenders on the Intel Xeon, at
# -O0 and -O1): a test whose second run crashes the tracer too runs a third time with the
# leak check alone off, its ASan and UBSan checks on, and must pass then.
readonly TRACER_CRASH="LeakSanitizer has encountered a fatal error"
log=$(mktemp)
readonly WINDOW_TESTS='^viewer_(xvfb|drag_4k|drag_mirrors|tuning|camera|camera_previews|pick)$'
if ! ctest --output-on-failure -j"$(nproc)" --timeout 900 -E "$WINDOW_TESTS" |
    tee "$log"; then
    grep -q "$TRACER_CRASH" "$log" || { rm -f "$log"; exit 1; }
    echo "sanitize: LeakSanitizer's tracer crashed at exit; running the failed tests once more"
    if ! ctest --output-on-failure --timeout 900 --rerun-failed | tee "$log"; then
        grep -q "$TRACER_CRASH" "$log" || { rm -f "$log"; exit 1; }
        echo "sanitize: the tracer crashed again; those tests once more without the leak" \
             "check (ASan and UBSan on)"
        ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --output-on-failure --timeout 900 \
            --rerun-failed
    fi
fi
rm -f "$log"
# Workaround (LeakSanitizer, GCC 12, and the GL/X stack): the real windows (viewer_xvfb,
# viewer_drag_4k and _mirrors, viewer_tuning, _camera, _pick), ASan and UBSan still on, but LeakSanitizer
# off: at exit two 56-byte
# blocks are reported whose allocating frame lies in a shared object already unloaded
# (dlclose'd by the GL/X stack at glfwTerminate), so no suppression can name it, and it
# cannot be our code, which is linked statically into the never-unloaded executable.
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --output-on-failure --timeout 900 -R "$WINDOW_TESTS"
