#!/usr/bin/env bash
# Benchmark (not a test) of one full SHPB run: the compression study's full-scale 2D
# specimen in the steel bar of cases/shpb/full-2d.toml (about 16,700 spheres, 300 us after the
# pulse arrives), on 1 and 2 threads. Prints the run's wall time, the wall time spent in the bars
# (their run before the pulse arrives included) and its share; the target is a bar share under 5 %.
#   bench/shpb_full_scale.sh [THREADS...]       e.g. bench/shpb_full_scale.sh 1 2
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads=("$@")
[ ${#threads[@]} -eq 0 ] && threads=(1 2)
printf "| threads | DEM steps | run wall [s] | bars [s] | bar share | plateau [1/s] | strength [MPa] | R at peak |\n|---|---|---|---|---|---|---|---|\n"
for t in "${threads[@]}"; do
  out="$(mktemp -d)"
  log="$("$root/build/kolsky" run "$root/cases/shpb/full-2d.toml" -q --threads "$t" -o "$out")"
  steps=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\1/p' <<<"$log")
  wall=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\2/p' <<<"$log")
  bars=$(sed -n 's/.*bars took \([0-9.e+-]*\) s (\([0-9.e+-]*\) % of the run).*/\1/p' <<<"$log")
  share=$(sed -n 's/.*bars took \([0-9.e+-]*\) s (\([0-9.e+-]*\) % of the run).*/\2/p' <<<"$log")
  red=$(sed -n 's/.*plateau strain rate \([0-9.e+-]*\) 1\/s (3-wave), dynamic strength \([0-9.e+-]*\) MPa (1-wave) at [0-9.e+-]* us, R = \([0-9.e+-]*\) at the peak.*/\1 | \2 | \3/p' <<<"$log")
  printf "| %s | %s | %.2f | %.3f | %.1f %% | %s |\n" "$t" "$steps" "$wall" "$bars" "$share" "$red"
  rm -rf "$out"
done
