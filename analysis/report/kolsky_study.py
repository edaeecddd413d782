#!/usr/bin/python3
"""Figures of `kolsky study accuracy` (issue 6): reads the study's study.csv and writes, per rate,
study-<rate>.png and .svg beside it: the error of f_c, strain at f_c, E (SHPB: plateau rate) and
broken bonds against wall time, log-log, one line per knob from coarse to fine, each point labelled
with its value and, with several seeds, its standard error as a bar; the noise floor (the base run against steps 1-3 ppm longer) as a grey band.

Usage: kolsky_study.py STUDY.csv [TITLE]. Needs Debian's python3-matplotlib.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

FLOOR = 1e-4  # % : errors below this (bit-identical results) are drawn on the floor
MARKERS = "osD^v<>ph*"


def number(text):
    try:
        v = float(text)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def main():
    path = sys.argv[1]
    title = sys.argv[2] if len(sys.argv) > 2 else ""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out_dir = os.path.dirname(os.path.abspath(path))
    rates = []
    for r in rows:
        if r["rate_per_s"] not in rates:
            rates.append(r["rate_per_s"])
    for rate in rates:
        mine = [r for r in rows if r["rate_per_s"] == rate]
        shpb = any(number(r.get("error_plateau_rate")) is not None for r in mine) or rate == "shpb"
        panels = [("f_c", "f_c"), ("strain_at_f_c", "strain at f_c"),
                  ("plateau_rate" if shpb else "E", "plateau strain rate" if shpb else "E (secant 10-40 %)"),
                  ("broken_fraction", "broken bonds at the end")]
        fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
        noise = {}  # the largest difference of the perturbed runs from the base, per quantity
        for r in mine:
            if r["knob"] == "noise" and r["reference"] == "0":
                for q, _ in panels:
                    e = number(r["error_" + q])
                    if e is not None:
                        noise[q] = max(noise.get(q, 0.0), e)
        knobs = [k for k in dict.fromkeys(r["knob"] for r in mine) if k != "noise"]
        for ax, (q, label) in zip(axes.flat, panels):
            for n, knob in enumerate(knobs):
                pts = [(number(r["wall_seconds"]), number(r["error_" + q]), r["value"], number(r.get("se_" + q)))
                       for r in mine if r["knob"] == knob and r["reference"] == "0" and r["status"] == "completed"]
                pts = [(t, max(100.0 * e, FLOOR), v, 100.0 * (se or 0.0)) for t, e, v, se in pts if t and e is not None]
                if not pts:
                    continue
                ys = [p[1] for p in pts]
                lower = [min(p[3], p[1] - FLOOR) for p in pts]  # a bar never below the floor of the log axis
                line = ax.errorbar([p[0] for p in pts], ys, yerr=[lower, [p[3] for p in pts]],
                                   marker=MARKERS[n % len(MARKERS)], label=knob, capsize=2)[0]
                for t, e, v, _ in pts:
                    ax.annotate(v, (t, e), textcoords="offset points", xytext=(3, 3), fontsize=7, color=line.get_color())
            if noise.get(q) is not None:
                ax.axhspan(FLOOR, max(100.0 * noise[q], FLOOR), color="0.85", zorder=0, label="noise floor (dt 1-3 ppm longer)")
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.set_yscale("log")
            ax.set_xlabel("wall time per run [s] (this machine)")
            ax.set_ylabel(f"|error| of {label} [%]")
            ax.grid(True, which="both", alpha=0.3)
        axes.flat[0].legend(fontsize=8)
        where = "SHPB" if rate == "shpb" else f"platen {rate} 1/s"
        fig.suptitle(f"What accuracy costs: {title} ({where}); error against each knob's finest value")
        fig.tight_layout()
        stem = os.path.join(out_dir, f"study-{rate}")
        for ext in ("png", "svg"):
            fig.savefig(f"{stem}.{ext}", dpi=130 if ext == "png" else None)
        plt.close(fig)
        print(f"  {stem}.png")


if __name__ == "__main__":
    main()
