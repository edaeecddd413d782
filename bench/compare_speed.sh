#!/usr/bin/env bash
# Interleaved A/B of two builds' benchmarks (this machine's speed swings by 2x from minute to minute,
# so a ratio means something only when the two run in turns, in the same minutes):
#
#   bench/compare_speed.sh OLD/kolsky_bench NEW/kolsky_bench [PAIRS] [-- BENCH OPTIONS]
#
# runs OLD and NEW PAIRS times each (default 3), alternating which goes first, and prints the
# one-thread and two-thread ns per particle-step of every run and the ratio NEW / OLD of their
# medians per case. Extra options go to both benchmarks (e.g. -- --only 2d --rate 1).
set -euo pipefail
old=$1 new=$2
pairs=${3:-3}
shift 2
[ $# -gt 0 ] && [ "$1" != "--" ] && shift
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
out=$(mktemp -d)
for ((k = 0; k < pairs; ++k)); do
  if ((k % 2 == 0)); then order="old new"; else order="new old"; fi
  for which in $order; do
    bin=$old; [ "$which" = new ] && bin=$new
    "$bin" "$@" > "$out/$which-$k.txt"
    echo "== $which (pair $k)"
    grep -E "^[0-9]D bonded|^\| [12] \|" "$out/$which-$k.txt"
  done
done
/usr/bin/python3 - "$out" "$pairs" <<'PY'
import glob, re, statistics, sys
out, pairs = sys.argv[1], int(sys.argv[2])
def cases(path):
    res, case = {}, None
    for line in open(path):
        m = re.match(r"(\dD) bonded", line)
        if m: case = m.group(1)
        m = re.match(r"\| (\d) \| ([\d.]+) \|", line)
        if m and case: res[(case, int(m.group(1)))] = float(m.group(2))
    return res
runs = {w: [cases(f"{out}/{w}-{k}.txt") for k in range(pairs)] for w in ("old", "new")}
print("case, threads: median ns/particle-step old -> new (new / old)")
for key in sorted(runs["old"][0]):
    o = statistics.median(r[key] for r in runs["old"]); n = statistics.median(r[key] for r in runs["new"])
    print(f"  {key[0]}, {key[1]} thread(s): {o:.1f} -> {n:.1f} ({n / o:.3f})")
PY
