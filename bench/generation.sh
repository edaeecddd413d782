#!/usr/bin/env bash
# Benchmark (not a test) of specimen generation (packing, mesostructure, bonds: the specimen build that
# `kolsky run` times as "generated in") against the sphere count: the 3D SHPB cylinder of
# cases/shpb/cylinder-3d.toml made 50 mm long (the full-size specimen's outline, Ø50 x 50 mm), its
# radii scaled by each factor given (1: 0.5-0.8 mm, about 42,000 spheres; N grows as factor^-3), each
# run for one step. Prints N, bonds, seconds and relaxation sweeps per size, the exponent between
# each size and the next (log t / log N), and the power law seconds = a N^p fitted over the sizes of
# 100,000 spheres and more (below them the mesostructure's placement, about 2 s whatever the sphere
# count, dominates), with what it gives at 2 million spheres.
#   bench/generation.sh [THREADS] [FACTORS...]     # default 2 threads, factors 2 1.26 1 0.8 0.63 0.5 0.4
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads="${1:-2}"
shift || true
factors=("$@")
[ ${#factors[@]} -gt 0 ] || factors=(2 1.26 1 0.8 0.63 0.5 0.4)
out="$(mktemp -d)"
table="$out/generation.tsv"
for f in "${factors[@]}"; do
  r_min=$(awk -v f="$f" 'BEGIN { printf "%.6g", 0.5 * f }')
  r_max=$(awk -v f="$f" 'BEGIN { printf "%.6g", 0.8 * f }')
  log="$out/run-$f.log"
  OMP_NUM_THREADS="$threads" "$root/build/kolsky" run "$root/cases/shpb/cylinder-3d.toml" -o "$out/run-$f" \
    --threads "$threads" --set stop.steps=1 --set 'particles.generate.size=["50 mm","50 mm","50 mm"]' \
    --set "particles.generate.r_min=$r_min mm" --set "particles.generate.r_max=$r_max mm" > "$log" 2>&1
  n=$(sed -n 's/^specimen: \([0-9]*\) spheres.*/\1/p' "$log")
  bonds=$(sed -n 's/.* spheres ([^)]*), \([0-9]*\) bonds.*/\1/p' "$log")
  seconds=$(sed -n 's/.*generated in \([0-9.e+-]*\) s (\([0-9]*\) relaxation sweeps.*/\1/p' "$log")
  sweeps=$(sed -n 's/.*generated in [0-9.e+-]* s (\([0-9]*\) relaxation sweeps.*/\1/p' "$log")
  printf "%s\t%s\t%s\t%s\t%s\n" "$f" "$n" "$bonds" "$seconds" "$sweeps" | tee -a "$table"
done
/usr/bin/python3 - "$table" <<'PY'
import sys, math
rows = [l.split("\t") for l in open(sys.argv[1]) if l.strip()]
rows.sort(key=lambda r: float(r[1]))
n = [float(r[1]) for r in rows]; t = [float(r[3]) for r in rows]
print("| radius factor | spheres | bonds | seconds | sweeps | exponent from the size before |\n|---|---|---|---|---|---|")
for k, r in enumerate(rows):
    step = f"{math.log(t[k] / t[k - 1]) / math.log(n[k] / n[k - 1]):.2f}" if k else ""
    print(f"| {r[0]} | {int(r[1]):,} | {int(r[2]):,} | {float(r[3]):.3g} | {r[4].strip()} | {step} |")
big = [(a, b) for a, b in zip(n, t) if a >= 1e5]
if len(big) >= 2:
    x = [math.log(a) for a, _ in big]; y = [math.log(b) for _, b in big]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    p = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
    a = math.exp(my - p * mx)
    print(f"fit over N >= 100,000: seconds = {a:.3g} N^{p:.3f}; at 2,000,000 spheres {a * 2e6 ** p:.0f} s")
PY
echo "logs: $out"
