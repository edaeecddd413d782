#!/usr/bin/python3
"""Figure of bench/scaling.sh: ns per particle-step against the particle count, 2D and 3D, 1 and 2
threads (left), and engine bytes per particle (right). Usage: scaling_figure.py SCALING.csv OUT.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1], newline="")))
fig, (cost, mem) = plt.subplots(1, 2, figsize=(11, 4.2))
for dim, colour in (("2", "tab:blue"), ("3", "tab:red")):
    for threads, style in (("1", "-o"), ("2", "--s")):
        pts = sorted((int(r["particles"]), float(r["ns_per_particle_step"])) for r in rows
                     if r["dim"] == dim and r["threads"] == threads)
        if pts:
            cost.plot([p[0] for p in pts], [p[1] for p in pts], style, color=colour, label=f"{dim}D, {threads} thread(s)")
    pts = sorted((int(r["particles"]), float(r["engine_bytes_per_particle"])) for r in rows
                 if r["dim"] == dim and r["threads"] == "1")
    if pts:
        mem.plot([p[0] for p in pts], [p[1] for p in pts], "-o", color=colour, label=f"{dim}D")
mem.axhline(400, color="0.5", ls=":", label="target 400")
for ax in (cost, mem):
    ax.set_xscale("log")
    ax.set_xlabel("spheres")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
cost.set_ylabel("ns per particle-step (flat = cost linear in N)")
cost.set_ylim(bottom=0)
mem.set_ylabel("engine bytes per particle")
mem.set_ylim(bottom=0)
fig.suptitle("Bonded platen benchmark, 1 1/s, this 2-core machine (bench/scaling.sh)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=130)
print(sys.argv[2])
