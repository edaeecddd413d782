#!/usr/bin/env bash
# Benchmark (not a test) of the full-size 3D SHPB run, cases/shpb/full-3d.toml (about 1.7 million
# spheres in a Ø50 x 50 mm cylinder), to failure on THREADS threads, then `kolsky export` and
# `kolsky fragments` on its run file. Prints the specimen build time ("generated in"), the run's
# steps, wall time and particle-steps per second, the peak resident memory of each command
# (/usr/bin/time), the run file's size and the reduction's strength, rate and R.
#   bench/shpb_full_3d.sh [THREADS] [OUTDIR]     # default 2 threads, a temporary directory
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads="${1:-2}"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
kolsky="$root/build/kolsky"
rss() { sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\).*/\1/p' "$1" | awk '{ printf "%.0f MB", $1 * 1024 / 1e6 }'; }
wall() { sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): \(.*\)/\1/p' "$1" | awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = 60 * s + $i; printf "%.1f s", s }'; }

/usr/bin/time -v -o "$out/run.time" "$kolsky" run "$root/cases/shpb/full-3d.toml" -o "$out/run" --threads "$threads" > "$out/run.log" 2>&1
/usr/bin/time -v -o "$out/export.time" "$kolsky" export "$out/run/run.h5" -o "$out/paraview" > "$out/export.log" 2>&1
/usr/bin/time -v -o "$out/fragments.time" "$kolsky" fragments "$out/run/run.h5" > "$out/fragments.log" 2>&1

log="$out/run.log"
spheres=$(sed -n 's/^specimen: \([0-9]*\) spheres.*/\1/p' "$log")
generated=$(sed -n 's/.*generated in \([0-9.e+-]*\) s.*/\1/p' "$log")
steps=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s (\([0-9.e+-]*\) M particle-steps\/s.*/\1 | \2 | \3/p' "$log")
reduced=$(sed -n 's/.*plateau strain rate \([0-9.e+-]*\) 1\/s (3-wave), dynamic strength \([0-9.e+-]*\) MPa (1-wave) at \([0-9.e+-]*\) us, R = \([0-9.e+-]*\) at the peak.*/\2 MPa at \3 us, \1 1\/s, R \4/p' "$log")
size=$(stat -c %s "$out/run/run.h5" | awk '{ printf "%.0f MB", $1 / 1e6 }')
fragments=$(sed -n 's/^  \([0-9]*\) fragments of.*largest holds \([0-9.e+-]*\) % of the mass.*/\1 fragments, the largest \2 % of the mass/p' "$out/fragments.log")
printf "| spheres | generated [s] | steps | run [s] | M particle-steps/s | whole run | run peak memory | run.h5 | export | export memory | fragments | fragments memory |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" "$spheres" "$generated" "$steps" "$(wall "$out/run.time")" \
  "$(rss "$out/run.time")" "$size" "$(wall "$out/export.time")" "$(rss "$out/export.time")" "$(wall "$out/fragments.time")" "$(rss "$out/fragments.time")"
echo "reduction: ${reduced:-not possible (see $log)}"
echo "fragments at the end: $fragments"
grep -E "^  broken bonds by interface" "$log" || true
echo "logs and files: $out"
