#!/usr/bin/env bash
# Benchmark (not a test) of the compression study's full-scale run at 100 1/s: the 2D specimen of
# cases/compression/full-2d.toml (50 x 50 mm, about 16,700 spheres, aggregates 1-8 mm, 5 % pores),
# run to its stop conditions on 1 and 2 threads. Prints wall time, steps and ns per particle-step of
# the whole run (specimen build excluded). The paper needed 1-2 days per run on a 3.3 GHz CPU.
#   bench/full_scale.sh [RATE] [THREADS...]       e.g. bench/full_scale.sh 100 1 2
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rate="${1:-100}"
shift || true
threads=("$@")
[ ${#threads[@]} -eq 0 ] && threads=(1 2)
printf "| rate [1/s] | threads | steps | particles | run wall [s] | ns / particle-step | f_c [MPa] |\n|---|---|---|---|---|---|---|\n"
for t in "${threads[@]}"; do
  out="$(mktemp -d)"
  log="$("$root/build/kolsky" run "$root/cases/compression/full-2d.toml" -q --threads "$t" -o "$out" \
         --set platen.strain_rate="$rate 1/s")"
  steps=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\1/p' <<<"$log")
  wall=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\2/p' <<<"$log")
  fc=$(sed -n 's/.*f_c = \([0-9.e+-]*\) MPa.*/\1/p' <<<"$log")
  # particles from the run's own report line (M particle-steps/s = steps * n / wall / 1e6)
  mps=$(sed -n 's/.*(\([0-9.e+-]*\) M particle-steps\/s.*/\1/p' <<<"$log")
  n=$(awk -v m="$mps" -v s="$steps" -v w="$wall" 'BEGIN{printf "%d", m * 1e6 * w / s + 0.5}')
  ns=$(awk -v m="$mps" 'BEGIN{printf "%.1f", 1e3 / m}')
  printf "| %s | %s | %s | %s | %s | %s | %s |\n" "$rate" "$t" "$steps" "$n" "$wall" "$ns" "$fc"
  rm -rf "$out"
done
