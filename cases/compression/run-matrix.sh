#!/usr/bin/env bash
# The compression study's case matrix (Nitka & Tejchman, Table 1 and Figs. 2-16): strain rates x
# aggregate variants, each one `kolsky run` of a base scene with --set overrides. Finished cases
# (their run.h5 has status "completed") are not rerun.
#
#   cases/compression/run-matrix.sh [BASE.toml] [OUT_DIR]      # default: full-2d.toml, out/matrix-<base>
#   RATES="1 10" VARIANTS="2 rigid" cases/compression/run-matrix.sh cases/compression/small-2d.toml
#
# Variants: 2, 5, 10 = breakable aggregate with E_c, C, T = factor x mortar; rigid = rigid clumps.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
base="${1:-$here/full-2d.toml}"
name="$(basename "$base" .toml)"
out="${2:-out/matrix-$name}"
rates="${RATES:-0.1 1 10 50 100 1000}"
variants="${VARIANTS:-2 5 10 rigid}"
kolsky="${KOLSKY:-$root/build/kolsky}"
mkdir -p "$out"
summary="$out/summary.csv"
[ -f "$summary" ] || echo "variant,rate_per_s,status,f_c_MPa,strain_at_f_c,E_GPa,transits_before_peak,wave_stress_ratio,broken_percent" > "$summary"
for v in $variants; do
  for rate in $rates; do
    dir="$out/agg-$v/rate-$rate"
    if [ -f "$dir/run.h5" ] && grep -q "run completed" "$dir/log.txt" 2>/dev/null; then
      echo "done already: $dir"; continue
    fi
    if [ "$v" = rigid ]; then set_agg=(--set concrete.aggregates=rigid); else set_agg=(--set concrete.aggregate_factor="$v"); fi
    # At 1000 1/s the load needs a strain of rate H0 / c = 0.025 to cross a 50 mm specimen once
    # (c about 2000 m/s): run to 0.08 so that f_c is taken after it arrived, as at the other rates.
    extra=()
    if awk "BEGIN{exit !($rate >= 500)}"; then extra=(--set stop.strain=0.08); fi
    mkdir -p "$dir"
    echo "running: aggregate $v, $rate 1/s -> $dir"
    status=0
    "$kolsky" run "$base" -q -o "$dir" "${set_agg[@]}" --set platen.strain_rate="$rate 1/s" "${extra[@]}" > "$dir/log.txt" 2>&1 || status=$?
    fc=$(sed -n 's/.*f_c = \([0-9.e+-]*\) MPa at strain \([0-9.e+-]*\).*/\1,\2/p' "$dir/log.txt")
    E=$(sed -n 's/.*  E = \([0-9.e+-]*\) GPa.*/\1/p' "$dir/log.txt")
    tr=$(sed -n 's/.*rho c v \/ f_c = \([0-9.e+-]*\), \([0-9.e+-]*\) wave transits.*/\2,\1/p' "$dir/log.txt")
    br=$(sed -n 's/.*tensile + shear): \(.*\)/\1/p' "$dir/log.txt" | sed 's/ (\([^)]*\))//g; s/,/;/g')
    echo "$v,$rate,$status,${fc:-,},${E:-},${tr:-,},\"$br\"" >> "$summary"
  done
done
echo "summary: $summary"
