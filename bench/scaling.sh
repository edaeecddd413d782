#!/bin/sh
# Cost against work: ns per particle-step of the bonded platen benchmark for 2D plates and 3D
# blocks of 10^3 to 10^6 spheres, on 1 and 2 threads, with engine memory and stage shares, into a CSV
# and a figure. Cost that grows linearly with the particle count is a flat line in the figure.
# The platen runs at 1 1/s so that no pair-list rebuild falls into the short timed windows of the
# large cases (at 100 1/s a rebuild every ~55 steps is 6 % of the 2D time; see the README's table).
# Timed steps shrink with the size to keep each window near 1e7-3e7 particle-steps.
#   bench/scaling.sh [OUT.csv] [FIGURE.png]      (default bench-scaling.csv, docs/scaling.png)
set -eu
BENCH=${BENCH:-build/bench/kolsky_bench}
OUT=${1:-bench-scaling.csv}
FIG=${2:-docs/scaling.png}
SIZES=${SIZES:-"1000 10000 100000 1000000"}
echo "dim,particles,threads,ns_per_particle_step,particle_steps_per_s,engine_bytes_per_particle,peak_rss_bytes_per_particle,stage_shares" > "$OUT"
for dim in 2 3; do
  for n in $SIZES; do
    if [ "$dim" = 2 ]; then work=30000000; least=40; else work=10000000; least=20; fi
    steps=$((work / n)); [ "$steps" -lt "$least" ] && steps=$least
    echo "${dim}D, $n spheres, $steps timed steps" >&2
    "$BENCH" --only ${dim}d --${dim}d-particles "$n" --${dim}d-steps "$steps" --rate 1 | awk -v dim="$dim" -F'|' '
      /^\| [0-9]+ \|/ { t = $2 + 0; ns[t] = $3 + 0; ps[t] = $5 + 0; bytes[t] = $7 + 0; order[++k] = t }
      /^3D bonded|^2D bonded/ { split($0, a, " "); n = a[4] + 0 }
      /stage shares at/ { line = $0; sub(/^ *stage shares at /, "", line); t = line + 0; sub(/^[0-9]+ thread\(s\): /, "", line); share[t] = line }
      /peak resident memory/ { match($0, /so far: [0-9.]+/); rss = substr($0, RSTART + 8, RLENGTH - 8) }
      END { for (i = 1; i <= k; ++i) { t = order[i]; printf "%s,%d,%d,%s,%s,%s,%s,\"%s\"\n", dim, n, t, ns[t], ps[t], bytes[t], rss, share[t] } }
    ' >> "$OUT"
  done
done
cat "$OUT"
/usr/bin/python3 "$(dirname "$0")/scaling_figure.py" "$OUT" "$FIG"
