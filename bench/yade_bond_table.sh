#!/usr/bin/env bash
# Benchmark (not a test) of a specimen bonded by YADE 2023.02a carried into Kolsky by the bond table
# of docs/coming-from.md: YADE bonds the spheres of cases/compression/small-2d.toml itself, with
# every bond's tensile strength scattered (bench/peers/yade_bond_table.py); Kolsky reads the table
# (particles.csv.bonds, each bond's own values), writes it back, and the values are compared with
# YADE's; then YADE and Kolsky squeeze that specimen at 10 1/s (bench/yade_conventions.sh).
#   bench/yade_bond_table.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
kolsky="$root/build/kolsky"
command -v yade > /dev/null || { echo "yade_bond_table.sh: needs YADE (apt-get install yade)" >&2; exit 2; }
out="$(mktemp -d)"
"$kolsky" specimen "$root/cases/compression/small-2d.toml" -o "$out/kolsky" > /dev/null
mkdir -p "$out/yade"
yade -n -x "$root/bench/peers/yade_bond_table.py" "$out/kolsky" "$out/yade" > "$out/yade.log" 2>&1
cat > "$out/from-yade.toml" <<TOML
# small-2d's table and loading on the specimen YADE bonded
dimension = 2
[concrete]
aggregate_factor = 2
[particles]
source = "csv"
[particles.csv]
file = "$out/yade/spheres.csv"
bonds = "$out/yade/bonds.csv"
[platen]
strain_rate = "10 1/s"
[damping]
alpha = 0.05
[stop]
strain = 0.01
post_peak_fraction = 0.5
TOML
"$kolsky" specimen "$out/from-yade.toml" -o "$out/back" > /dev/null
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
rows = lambda p: list(csv.DictReader(l for l in open(p) if not l.startswith("#")))
yade, back = rows(f"{out}/yade/bonds.csv"), rows(f"{out}/back/bonds.csv")
assert len(yade) == len(back), (len(yade), len(back))
worst = {}
for a, b in zip(yade, back):
    assert {a["i"], a["j"]} == {b["i"], b["j"]}
    for c in ("U_0_m", "k_n_N_per_m", "k_s_N_per_m", "tensile_strength_N", "cohesion_N", "tan_friction"):
        u, v = float(a[c]), float(b[c])
        worst[c] = max(worst.get(c, 0.0), abs(u - v) / abs(u) if u else abs(v))
print(f"{len(yade)} bonds from YADE; largest relative difference of Kolsky's values to YADE's:")
print("  " + ", ".join(f"{c} {e:.2g}" for c, e in worst.items()))
PY
"$root/bench/yade_conventions.sh" "$out/from-yade.toml"
