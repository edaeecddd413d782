#!/usr/bin/env bash
# The fast tests (ctest label "fast") built with AddressSanitizer and UndefinedBehaviorSanitizer,
# into build-sanitize: any out-of-bounds access, use after free, leak, signed overflow or other
# undefined behaviour found there fails its test.
#   tests/sanitize.sh [ctest options]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKOLSKY_SANITIZE=ON > /dev/null
cmake --build build-sanitize -j"$(nproc)"
# detect_leaks: the leak checker runs at exit. HDF5 keeps its library state to the end on purpose
# (H5dont_atexit, app/main.cpp), which is reachable memory, not a leak.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize -L fast --output-on-failure -j"$(nproc)" "$@"
