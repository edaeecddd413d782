#!/usr/bin/env bash
# Benchmark (not a test) of beams in bending to failure: a 2D notched mortar beam of about 20,000
# spheres (cases/bending/notched-mortar-2d.toml scaled to W = 48 mm: 240 x 48 mm, S = 192 mm, a cut
# notch of a/W = 0.3, 10 mm/s) and the 3D notched prism of about 50,000 (cases/bending/
# senb-prism-3d.toml), each quasi-static to the load's fall after its peak, and the reinforced short
# beam of cases/bending/rc-short-beam-2d.toml to 0.7 mm. Prints wall time, steps,
# spheres and ns per particle-step of each run (specimen build excluded), and K_IC.
#   bench/bending.sh [THREADS]       e.g. bench/bending.sh 2
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads="${1:-2}"
printf "| case | threads | spheres | steps | run wall [s] | ns / particle-step | K_IC [MPa m^0.5] |\n|---|---|---|---|---|---|---|\n"
run_case() {
  local name="$1" scene="$2"
  shift 2
  local out log
  out="$(mktemp -d)"
  log="$("$root/build/kolsky" run "$scene" -q --threads "$threads" -o "$out" "$@")"
  local steps wall mps n ns k
  steps=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\1/p' <<<"$log")
  wall=$(sed -n 's/^  \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\2/p' <<<"$log")
  mps=$(sed -n 's/.*(\([0-9.e+-]*\) M particle-steps\/s.*/\1/p' <<<"$log")
  n=$(awk -v m="$mps" -v s="$steps" -v w="$wall" 'BEGIN{printf "%d", m * 1e6 * w / s + 0.5}')
  ns=$(awk -v m="$mps" 'BEGIN{printf "%.1f", 1e3 / m}')
  k=$(sed -n 's/.*K_IC = \([0-9.e+-]*\) MPa.*/\1/p' <<<"$log")
  printf "| %s | %s | %s | %s | %s | %s | %s |\n" "$name" "$threads" "$n" "$steps" "$wall" "$ns" "$k"
  rm -rf "$out"
}
run_case "2D notched beam, W = 48 mm" "$root/cases/bending/notched-mortar-2d.toml" \
  --set 'particles.generate.size=["240 mm", "48 mm"]' --set bending.span="192 mm" --set bending.roller_radius="12 mm" \
  --set particles.notch.width="0 mm" --set stop.deflection="0.72 mm"
run_case "3D notched prism 30 x 30 x 110 mm" "$root/cases/bending/senb-prism-3d.toml"
run_case "2D reinforced short beam 80 x 40 mm" "$root/cases/bending/rc-short-beam-2d.toml"
