#!/usr/bin/env bash
# Builds the fuzz targets with clang's libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer
# into build-fuzz and runs each for RUNS executions (default 1,000,000), growing a corpus in
# build-fuzz/corpus/<target> from the seeds. A finding stops its target with the input that made
# it (crash-*, leak-*, oom-*, timeout-* in build-fuzz); add such an input to tests/fuzz/seeds/<target>
# once it is fixed, so that the ordinary suite replays it.
#   tests/fuzz/run.sh [RUNS] [TARGET...]     (needs clang and libclang-rt-14-dev, Debian 12)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-1000000}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene sphere_csv label_image lab_csv)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKOLSKY_FUZZ=ON > /dev/null
for t in "${targets[@]}"; do cmake --build build-fuzz -j"$(nproc)" --target "kolsky_fuzz_$t"; done
export ASAN_OPTIONS=detect_leaks=1
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  seeds=(tests/fuzz/seeds/$t)
  [ "$t" = scene ] && seeds+=(cases tests/malformed)
  echo "== $t: $runs executions"
  (cd build-fuzz && "./tests/fuzz/kolsky_fuzz_$t" -runs="$runs" -max_len=4096 -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 "../$corpus" "${seeds[@]/#/../}" 2>&1 | grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY|Done")
done
