#!/usr/bin/env bash
# Benchmark (not a test) of the [contacts] conventions against YADE 2023.02a (Debian package yade,
# docs/conventions.md): the small concrete of cases/compression/small-2d.toml (mortar, aggregates,
# ITZ, pores), written by `kolsky specimen` and loaded into YADE by bench/peers/yade_run.py with
# Kolsky's values for every bond, squeezed at 10 1/s with the same platen speed, damping and fixed
# time step by YADE, by Kolsky with its own conventions, and by Kolsky with contacts.preset = "yade"
# (and the platens far stiffer than the spheres, as the YADE script makes them). Prints each run's
# peak top-platen force and when it came, and each Kolsky run's force against YADE's over the rise
# and after the peak.
#   bench/yade_conventions.sh [SCENE]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
scene="${1:-$root/cases/compression/small-2d.toml}"
kolsky="$root/build/kolsky"
command -v yade > /dev/null || { echo "yade_conventions.sh: needs YADE (apt-get install yade)" >&2; exit 2; }
out="$(mktemp -d)"
"$kolsky" specimen "$scene" -o "$out/specimen" > /dev/null
dt=$("$kolsky" run "$scene" --explain -o "$out/explain" | sed -n 's/^time step \([0-9.e+-]*\) s.*/\1/p')
dim=$(sed -n 's/^dimension = \([23]\).*/\1/p' "$scene")
rate=$(sed -n 's/^strain_rate = "\([0-9.e+-]*\) 1\/s".*/\1/p' "$scene")
speed=$(/usr/bin/python3 - "$out/specimen/spheres.csv" "$dim" "$rate" <<'PY'
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
axis = "y" if sys.argv[2] == "2" else "z"
print(f"{float(sys.argv[3]) * (max(float(r[axis]) + float(r['r']) for r in rows) - min(float(r[axis]) - float(r['r']) for r in rows)):.17g}")
PY
)
common=(--set time_step.fixed="$dt s" --set output.sample_every=20 -q)
"$kolsky" run "$scene" -o "$out/kolsky" "${common[@]}" > "$out/kolsky.log"
"$kolsky" run "$scene" -o "$out/kolsky-yade" "${common[@]}" --set contacts.preset=yade --set platen.E_c="1e13 Pa" > "$out/kolsky-yade.log"
steps=$(sed -n 's/^  \([0-9]*\) steps in .*/\1/p' "$out/kolsky.log")
yade -n -j 1 -x "$root/bench/peers/yade_run.py" "$out/specimen" "$dim" "$dt" "$steps" "$speed" 0.05 "$out/yade.csv" 20 > "$out/yade.log" 2>&1
/usr/bin/python3 - "$out" "$dim" <<'PY'
import csv, sys
import numpy as np
out, dim = sys.argv[1], sys.argv[2]
def series(path, t, f):
    rows = [l for l in open(path) if not l.startswith("#")]
    r = list(csv.reader(rows))
    i, j = r[0].index(t), r[0].index(f)
    return np.array([float(x[i]) for x in r[1:]]), np.abs(np.array([float(x[j]) for x in r[1:]]))
axis = "y" if dim == "2" else "z"
ty, fy = series(f"{out}/yade.csv", "time_s", "top_force_N")
peak = fy.argmax()
print(f"| run | peak top force [N] | at [us] | peak / YADE's | mean |F - F_YADE| / F_YADE,peak before / after YADE's peak |")
print("|---|---|---|---|---|")
print(f"| YADE 2023.02a | {fy[peak]:.4g} | {1e6 * ty[peak]:.4g} | 1 | |")
for name, label in (("kolsky", "Kolsky, its conventions"), ("kolsky-yade", 'Kolsky, contacts.preset = "yade"')):
    tk, fk = series(f"{out}/{name}/series.csv", "time [s]", f"wall_top_force_{axis} [N]")
    fk_at = np.interp(ty, tk, fk, right=np.nan)
    ok = ~np.isnan(fk_at)
    before = np.mean(np.abs(fk_at[:peak] - fy[:peak])) / fy[peak]
    after = np.nanmean(np.abs(fk_at[peak:][ok[peak:]] - fy[peak:][ok[peak:]])) / fy[peak]
    p = fk.argmax()
    print(f"| {label} | {fk[p]:.4g} | {1e6 * tk[p]:.4g} | {fk[p] / fy[peak]:.3f} | {before:.3f} / {after:.3f} |")
PY
echo "logs: $out"
