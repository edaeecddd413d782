#!/usr/bin/env bash
# Benchmark (not a test) of Kolsky against YADE 2023.02a (Debian package yade) on the same bonded
# specimens: bench/peers/plate-2d.toml (about 10,000 spheres) and block-3d.toml (about 19,000 spheres),
# built once by Kolsky and written by `kolsky specimen` (spheres, bonds with their law values),
# which bench/peers/yade_run.py loads into YADE with the same law values per bond, platens, damping
# and time step. Each round runs Kolsky and YADE on 1 and then 2 threads, one after the other, so
# every ratio compares runs of the same minutes (this machine's speed swings by 2x). Prints ns per
# particle-step per run, the medians, YADE / Kolsky per thread count, each code's gain from its
# second thread, the top platen's force after the timed steps in both (the same loading: they agree
# before the first crack), and Kolsky's engine bytes per particle (Simulation::memory_bytes).
#   bench/peers.sh [ROUNDS] [STEPS]      # default 3 rounds of 2000 steps
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rounds="${1:-3}"
steps="${2:-2000}"
kolsky="$root/build/kolsky"
command -v yade > /dev/null || { echo "peers.sh: needs YADE (apt-get install yade)" >&2; exit 2; }
out="$(mktemp -d)"
table="$out/runs.tsv"
for name in plate-2d block-3d; do
  scene="$root/bench/peers/$name.toml"
  dim=$(sed -n 's/^dimension = \([23]\).*/\1/p' "$scene")
  "$kolsky" specimen "$scene" -o "$out/$name" > "$out/$name-specimen.log"
  dt=$("$kolsky" run "$scene" --explain -o "$out/explain" | sed -n 's/^time step \([0-9.e+-]*\) s.*/\1/p')
  # The platen's speed: strain rate x the specimen's height along the loading axis (y in 2D, z in 3D).
  rate=$(sed -n 's/^strain_rate = "\([0-9.e+-]*\) 1\/s".*/\1/p' "$scene")
  speed=$(/usr/bin/python3 - "$out/$name/spheres.csv" "$dim" "$rate" <<'PY'
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
axis = "y" if sys.argv[2] == "2" else "z"
lo = min(float(r[axis]) - float(r["r"]) for r in rows)
hi = max(float(r[axis]) + float(r["r"]) for r in rows)
print(f"{float(sys.argv[3]) * (hi - lo):.17g}")
PY
)
  for round in $(seq "$rounds"); do
    for t in 1 2; do
      log="$out/$name-kolsky-$t-$round.log"
      # The YADE side runs a warm-up of STEPS / 20 steps before the timed ones: Kolsky runs them too
      # (and times them), so that both forces are read at the same step. YADE records nothing;
      # Kolsky samples its ledger and series at the first and the last step only (a run's default of
      # 2,000 rows would sample every step of so short a run; a run of 10^5 steps and more samples
      # every 50th or less).
      total=$((steps + (steps / 20 > 10 ? steps / 20 : 10)))
      "$kolsky" run "$scene" -q -o "$out/$name-run" --threads "$t" --fixed-threads --set stop.steps="$total" --set output.sample_every="$((total - 1))" > "$log"
      rate_k=$(sed -n 's/^  [0-9]* steps in [0-9.e+-]* s (\([0-9.e+-]*\) M particle-steps\/s.*/\1/p' "$log")
      force_k=$(/usr/bin/python3 - "$out/$name-run/series.csv" "$dim" <<'PY'
import csv, sys
rows = [l for l in open(sys.argv[1]) if not l.startswith("#")]
r = list(csv.reader(rows))
col = r[0].index("wall_top_force_" + ("y" if sys.argv[2] == "2" else "z") + " [N]")
print(abs(float(r[-1][col])))
PY
)
      printf "%s\tkolsky\t%s\t%s\t%s\n" "$name" "$t" "$(awk -v r="$rate_k" 'BEGIN { printf "%.4g", 1e3 / r }')" "$force_k" | tee -a "$table"
      ylog="$out/$name-yade-$t-$round.log"
      yade -n -j "$t" -x "$root/bench/peers/yade_run.py" "$out/$name" "$dim" "$dt" "$steps" "$speed" 0.05 > "$ylog" 2>&1
      ns_y=$(sed -n 's/.*ns_per_particle_step=\([0-9.e+-]*\).*/\1/p' "$ylog")
      force_y=$(sed -n 's/.*top_force_N=\([0-9.e+-]*\).*/\1/p' "$ylog")
      printf "%s\tyade\t%s\t%s\t%s\n" "$name" "$t" "$ns_y" "$force_y" | tee -a "$table"
    done
  done
done
/usr/bin/python3 - "$table" <<'PY'
import sys, statistics as st
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
print("\n| specimen | threads | Kolsky ns/particle-step | YADE ns/particle-step | YADE / Kolsky | top force Kolsky / YADE [N] |")
print("|---|---|---|---|---|---|")
med = {}
for name in dict.fromkeys(r[0] for r in rows):
    for t in ("1", "2"):
        k = [float(r[3]) for r in rows if r[0] == name and r[1] == "kolsky" and r[2] == t]
        y = [float(r[3]) for r in rows if r[0] == name and r[1] == "yade" and r[2] == t]
        fk = [float(r[4]) for r in rows if r[0] == name and r[1] == "kolsky" and r[2] == t][-1]
        fy = [float(r[4]) for r in rows if r[0] == name and r[1] == "yade" and r[2] == t][-1]
        # The ratio of each round's pair, then their median: a pair shares its minutes.
        ratio = st.median(b / a for a, b in zip(k, y))
        med[name, t] = (st.median(k), st.median(y))
        print(f"| {name} | {t} | {st.median(k):.4g} | {st.median(y):.4g} | {ratio:.1f}x | {fk:.4g} / {fy:.4g} |")
for name in dict.fromkeys(r[0] for r in rows):
    (k1, y1), (k2, y2) = med[name, "1"], med[name, "2"]
    print(f"{name}: second thread gains Kolsky {k1 / k2:.2f}x, YADE {y1 / y2:.2f}x")
PY
for name in plate-2d block-3d; do
  sed -n "s/^  engine memory .*(\([0-9.e+-]*\) bytes per sphere).*/$name: Kolsky's engine \1 bytes per sphere/p" "$out/$name-kolsky-1-1.log"
done
echo "logs: $out"
