#!/usr/bin/env bash
# Smoke run of the scene-file fuzzer: builds it with clang (libFuzzer + ASan + UBSan) in
# build-fuzz/ and fuzzes for FUZZ_SECONDS (default 30) starting from a copy of
# fuzz/corpus/, so CI never writes into the checked-in seeds. Any crash, sanitizer
# report or escaping exception fails it; the reproducer is left in build-fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly BUILD=build-fuzz
readonly SECONDS_TO_FUZZ="${FUZZ_SECONDS:-30}"

CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DRAYCASTER_BUILD_FUZZER=ON -DRAYCASTER_BUILD_TESTS=OFF -DRAYCASTER_BUILD_BENCH=OFF \
    -DRAYCASTER_BUILD_VIEWER=OFF
cmake --build "$BUILD" --target scene_file_fuzzer -j"$(nproc)"

work="$BUILD/corpus-run"
rm -rf "$work" "$BUILD/artifacts"
mkdir -p "$work" "$BUILD/artifacts"
cp fuzz/corpus/* "$work/"
# -error_exitcode is libFuzzer's default 77 for findings; set explicitly so the intent is
# visible. -rss_limit_mb bounds a pathological input's memory rather than the runner's.
"$BUILD/fuzz/scene_file_fuzzer" -max_total_time="$SECONDS_TO_FUZZ" -print_final_stats=1 \
    -error_exitcode=77 -rss_limit_mb=2048 -dict=fuzz/scene_file.dict \
    -artifact_prefix="$BUILD/artifacts/" "$work"
echo "fuzz: no findings in ${SECONDS_TO_FUZZ}s"
