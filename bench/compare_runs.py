#!/usr/bin/python3
"""Compares two run.h5 files of the same scene bit for bit: every dataset of /series, the final state
(/particles, /bonds), the snapshots and the loading's own groups, with NaN equal to NaN. Timings
(/pipeline/seconds, /meta wall_seconds) and the build's own attributes are not compared; numbers in
/meta that differ, and a scene text that differs (its comments, say), are listed as notes. Exit 0 when the compared datasets are identical, 1 otherwise.

usage: compare_runs.py A/run.h5 B/run.h5
"""
import sys

import h5py
import numpy as np

SKIP_DATASETS = {"/pipeline/seconds", "/pipeline/stage"}
# The scene's text (the input: its comments may change) is compared apart, as a note.
NOTE_DATASETS = {"/meta/scene"}
SKIP_ATTRIBUTES = {"wall_seconds", "git_revision", "threads", "version", "instruction_set", "scene_path"}


def datasets(f):
    # By walking the groups, not visititems: that visits an object once, and /snapshots/end is a
    # second name for the final state's datasets.
    out = {}

    def walk(group, prefix):
        for key in group:
            obj = group[key]
            if isinstance(obj, h5py.Dataset):
                out[prefix + key] = obj
            elif isinstance(obj, h5py.Group):
                walk(obj, prefix + key + "/")

    walk(f, "/")
    return out


def same(a, b):
    if a.shape != b.shape or a.dtype.kind != b.dtype.kind:
        return False
    if a.dtype.kind == "f":
        return bool(np.array_equal(a.view(np.uint64 if a.dtype.itemsize == 8 else np.uint32),
                                   b.view(np.uint64 if b.dtype.itemsize == 8 else np.uint32))
                    or np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as fa, h5py.File(sys.argv[2], "r") as fb:
        da, db = datasets(fa), datasets(fb)
        differ, compared = [], 0
        for name in sorted(set(da) | set(db)):
            if name in SKIP_DATASETS:
                continue
            if name in NOTE_DATASETS:
                if name in da and name in db and not same(np.asarray(da[name][()]), np.asarray(db[name][()])):
                    print(f"  note: {name} (the scene text) differs")
                continue
            if name not in da or name not in db:
                if name.startswith(("/series", "/particles", "/bonds", "/snapshots")):
                    differ.append(f"{name}: only in {'A' if name in da else 'B'}")
                continue
            compared += 1
            a, b = np.asarray(da[name][()]), np.asarray(db[name][()])
            if not same(a, b):
                where = ""
                if a.shape == b.shape and a.dtype.kind == "f":
                    bad = np.argwhere(~((a == b) | (np.isnan(a) & np.isnan(b))))
                    where = f" (first at {tuple(bad[0])}: {a[tuple(bad[0])]!r} vs {b[tuple(bad[0])]!r}, {len(bad)} values)"
                differ.append(f"{name}: differs{where}")
        notes = []
        ma, mb = fa["meta"].attrs, fb["meta"].attrs
        for k in sorted(set(ma) & set(mb)):
            if k in SKIP_ATTRIBUTES:
                continue
            if np.asarray(ma[k]).dtype.kind == "f" and not same(np.asarray(ma[k]), np.asarray(mb[k])):
                notes.append(f"/meta {k}: {ma[k]!r} vs {mb[k]!r}")
    for n in notes:
        print("  note:", n)
    for d in differ:
        print("  DIFFERS:", d)
    print(f"{'identical' if not differ else 'DIFFERENT'}: {compared} datasets compared")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
