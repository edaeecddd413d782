#!/usr/bin/env bash
# Threads under contention: `kolsky run` on 1 thread and on 2 with one core taken by a busy loop,
# interleaved (this machine's speed swings from minute to minute; a ratio of runs made in turns
# does not), and the same on an idle machine, where the governor must cost nothing against
# --fixed-threads:
#
#   bench/contention.sh [KOLSKY] [PAIRS] [-- RUN OPTIONS]
#
# KOLSKY defaults to build/kolsky, PAIRS to 3; the scene is the quick start at 2 1/s (about 4 s on
# one thread here). Times are whole runs (generation, packing, output included), from /usr/bin/time.
set -euo pipefail
cd "$(dirname "$0")/.."
kolsky=${1:-build/kolsky}
pairs=${2:-3}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && [ "$1" != "--" ] && shift
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
extra=("$@")
scene=cases/quickstart.toml
out=$(mktemp -d)
run() {  # label, then kolsky options
  local label=$1
  shift
  rm -rf "$out/run"
  local t0 t1
  t0=$(date +%s.%N)
  "$kolsky" run "$scene" --set platen.strain_rate=2 -o "$out/run" -q "${extra[@]}" "$@" > "$out/log"
  t1=$(date +%s.%N)
  local seconds
  seconds=$(awk "BEGIN { print $t1 - $t0 }")
  echo "$label $seconds" >> "$out/times"
  printf '%-22s %6.2f s  %s\n' "$label" "$seconds" "$(grep -o '[0-9]* threads\? ([^)]*)\|, [0-9] threads\?)' "$out/log" | head -1)"
}
busy() { while :; do :; done; }
for ((k = 0; k < pairs; ++k)); do
  busy &
  neighbour=$!
  if ((k % 2 == 0)); then
    run busy-1-thread --threads 1
    run busy-2-threads --threads 2
    run busy-2-fixed --threads 2 --fixed-threads
  else
    run busy-2-fixed --threads 2 --fixed-threads
    run busy-2-threads --threads 2
    run busy-1-thread --threads 1
  fi
  kill "$neighbour"
  wait "$neighbour" 2> /dev/null || true
  if ((k % 2 == 0)); then
    run idle-2-threads --threads 2
    run idle-2-fixed --threads 2 --fixed-threads
  else
    run idle-2-fixed --threads 2 --fixed-threads
    run idle-2-threads --threads 2
  fi
done
/usr/bin/python3 - "$out/times" <<'PY'
import statistics, sys
t = {}
for line in open(sys.argv[1]):
    label, s = line.split()
    t.setdefault(label, []).append(float(s))
m = {k: statistics.median(v) for k, v in t.items()}
print("medians: " + ", ".join(f"{k} {v:.2f} s" for k, v in sorted(m.items())))
print(f"busy core: 2 threads / 1 thread = {m['busy-2-threads'] / m['busy-1-thread']:.3f} "
      f"(fixed 2 threads: {m['busy-2-fixed'] / m['busy-1-thread']:.2f})")
print(f"idle: 2 threads (governed) / 2 fixed = {m['idle-2-threads'] / m['idle-2-fixed']:.3f}")
PY
rm -rf "$out"
