#!/usr/bin/env bash
# The SHPB rate ladder: target plateau rates of 50, 100, 200, 500 and 1000 1/s, each run
# without and with a pulse shaper, the striker (and disc) sized by `kolsky shpb-design` from the 1D
# estimates. Every run reports the rate it achieved, the dynamic strength and R at the peak. Finished
# runs (log says "run completed") are not rerun.
#
#   cases/shpb/run-ladder.sh [SCENE.toml] [OUT_DIR]     # default: small-2d.toml, out/ladder-<scene>
#   RATES="100 200" cases/shpb/run-ladder.sh cases/shpb/cylinder-3d.toml
#
# The design needs the specimen's expected strength at each rate; the defaults are the small 2D
# concrete's platen f_c (README, case matrix; 200 and 500 1/s interpolated), failure strain 0.003 and
# c_s 2000 m/s. A disc that would be wider than the bar is not run (the design says why).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
base="${1:-$here/small-2d.toml}"
name="$(basename "$base" .toml)"
out="${2:-out/ladder-$name}"
rates="${RATES:-50 100 200 500 1000}"
kolsky="${KOLSKY:-$root/build/kolsky}"
failure_strain="${FAILURE_STRAIN:-0.003}"
wave_speed="${WAVE_SPEED:-2000 m/s}"
strength_at() {  # expected strength [MPa] at a rate: the small concrete's platen f_c
  case "$1" in 50) echo 9.3 ;; 100) echo 13 ;; 200) echo 20 ;; 500) echo 35 ;; 1000) echo 54 ;; *) echo 20 ;; esac
}
mkdir -p "$out"
summary="$out/summary.csv"
[ -f "$summary" ] || echo "target_rate_per_s,shaper,status,striker_m_s,striker_m,plateau_rate_per_s,strength_MPa,peak_time_us,R_at_peak,bar_share_percent" > "$summary"
for rate in $rates; do
  design="$("$kolsky" shpb-design "$base" --rate "$rate" --strength "$(strength_at "$rate") MPa" \
             --failure-strain "$failure_strain" --wave-speed "$wave_speed")"
  v=$(sed -n 's/.*--set shpb.striker.velocity="\([0-9.e+-]*\) m\/s".*/\1/p' <<<"$design")
  L=$(sed -n 's/.*--set shpb.striker.length="\([0-9.e+-]*\) m".*/\1/p' <<<"$design")
  d=$(sed -n 's/.*pulse shaper: .* a disc \([0-9.e+-]*\) mm across, \([0-9.e+-]*\) mm thick.*/\1/p' <<<"$design")
  h=$(sed -n 's/.*pulse shaper: .* a disc \([0-9.e+-]*\) mm across, \([0-9.e+-]*\) mm thick.*/\2/p' <<<"$design")
  for shaper in no yes; do
    dir="$out/rate-$rate/shaper-$shaper"
    mkdir -p "$dir"
    echo "$design" > "$dir/design.txt"
    if grep -q "run completed" "$dir/log.txt" 2>/dev/null; then echo "done already: $dir"; continue; fi
    sets=(--set shpb.striker.velocity="$v m/s" --set shpb.striker.length="$L m")
    if [ "$shaper" = yes ]; then
      if grep -q "would be wider" <<<"$design"; then
        echo "$rate,yes,not run: disc wider than the bar,$v,$L,,,,," >> "$summary"
        echo "skipped: $dir (the disc would be wider than the bar)"; continue
      fi
      sets+=(--set shpb.pulse_shaper.diameter="$d mm" --set shpb.pulse_shaper.thickness="$h mm")
    fi
    echo "running: $rate 1/s, shaper $shaper (striker $v m/s, $L m) -> $dir"
    status=0
    "$kolsky" run "$base" -q -o "$dir" "${sets[@]}" > "$dir/log.txt" 2>&1 || status=$?
    red=$(sed -n 's/.*plateau strain rate \([0-9.e+-]*\) 1\/s (3-wave), dynamic strength \([0-9.e+-]*\) MPa (1-wave) at \([0-9.e+-]*\) us, R = \([0-9.e+-]*\) at the peak.*/\1,\2,\3,\4/p' "$dir/log.txt")
    share=$(sed -n 's/.*bars took [0-9.e+-]* s (\([0-9.e+-]*\) % of the run).*/\1/p' "$dir/log.txt")
    echo "$rate,$shaper,$status,$v,$L,${red:-,,,},${share:-}" >> "$summary"
  done
done
echo "summary: $summary"
