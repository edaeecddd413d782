#!/usr/bin/env bash
# Does LAMMPS read the data file `kolsky specimen --format lammps` writes? Debian 12's LAMMPS
# (29 Sep 2021, package lammps) predates atom_style bpm/sphere, so the Atoms columns (bpm/sphere:
# id molecule type diameter density x y z) are put in the order of atom_style hybrid sphere bond
# (id type x y z diameter density molecule); LAMMPS reads the file and writes it back
# (write_data), and the atoms and bonds it wrote are compared with Kolsky's.
#   bench/peers/lammps_read.sh [SCENE]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scene="${1:-$root/cases/compression/small-2d.toml}"
command -v lmp > /dev/null || { echo "lammps_read.sh: needs LAMMPS (apt-get install lammps)" >&2; exit 2; }
out="$(mktemp -d)"
"$root/build/kolsky" specimen "$scene" -o "$out" --format lammps > /dev/null
awk '/^Atoms/ {print "Atoms # hybrid"; atoms = 1; next} /^Bonds/ {atoms = 0}
     {if (atoms && NF == 8) print $1, $3, $6, $7, $8, $4, $5, $2; else print}' "$out/specimen.data" > "$out/hybrid.data"
cat > "$out/in.read" <<LMP
units si
dimension 3
boundary f f f
atom_style hybrid sphere bond
read_data $out/hybrid.data extra/bond/per/atom 16
write_data $out/back.data nocoeff
LMP
lmp -in "$out/in.read" -log "$out/log.lammps" > /dev/null
/usr/bin/python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
def section(path, name):
    lines = open(path).read().split("\n")
    start = next(k for k, l in enumerate(lines) if l.startswith(name)) + 2
    rows = []
    for l in lines[start:]:
        if not l.strip():
            break
        rows.append(l.split())
    return rows
kolsky = {int(r[0]): r for r in section(f"{out}/specimen.data", "Atoms")}
lammps = {int(r[0]): r for r in section(f"{out}/back.data", "Atoms")}
assert kolsky.keys() == lammps.keys(), "atom IDs differ"
worst = 0.0
for k, r in kolsky.items():
    q = lammps[k]
    worst = max(worst, max(abs(float(r[5 + c]) - float(q[2 + c])) for c in range(3)))
    assert (r[2], r[1]) == (q[1], q[7]), f"atom {k}: type or molecule differ"
    assert abs(float(r[3]) - float(q[5])) <= 1e-15 * float(r[3]), f"atom {k}: diameter differs"
bonds = lambda path: sorted((r[1], *sorted((int(r[2]), int(r[3])))) for r in section(path, "Bonds"))
same = bonds(f"{out}/specimen.data") == bonds(f"{out}/back.data")
print(f"LAMMPS read {len(kolsky)} atoms (largest position difference {worst:g} m) and "
      f"{len(bonds(f'{out}/back.data'))} bonds ({'the same' if same else 'NOT the same'} pairs and types)")
sys.exit(0 if same else 1)
PY
