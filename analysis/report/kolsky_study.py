#!/usr/bin/python3
"""Figures of `kolsky study accuracy`: reads the study's study.csv and writes, per rate, study-<rate>.png
and .svg beside it: the error of f_c, strain at f_c, E and broken bonds (where the loading measures its
rate, as a bar does: the dynamic strength, plateau rate, broken bonds and fragment x50) against wall
time, log-log, one line per knob from coarse to fine, each point labelled with its value, hollow where
the error is within twice its standard error over the seeds; the noise floor (the base run against
steps 1-3 ppm longer) as a grey band. A rate label that is not a number is the test's name (its rate
is measured, not prescribed).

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
        measured = any(number(r.get("error_plateau_rate")) is not None for r in mine) or number(rate) is None
        if measured:
            panels = [("f_c", "dynamic strength (1-wave peak)"), ("plateau_rate", "plateau strain rate"),
                      ("broken_fraction", "broken bonds at the end"), ("x50", "fragment size x50 at the end")]
        else:
            panels = [("f_c", "f_c"), ("strain_at_f_c", "strain at f_c"), ("E", "E (secant 10-40 %)"),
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
        # E is the secant 10-40 % of f_c: a modulus only where the run is not wave dominated.
        wave = any(r["reference"] == "1" and r.get("wave_dominated") == "1" for r in mine)
        for ax, (q, label) in zip(axes.flat, panels):
            if q == "E" and wave:
                ax.text(0.5, 0.5, "E not judged: the reference runs are wave dominated\n"
                        "(the 10-40 % secant is the impact, not a modulus)", ha="center", va="center",
                        transform=ax.transAxes, fontsize=9)
                ax.set_axis_off()
                continue
            for n, knob in enumerate(knobs):
                pts = [(number(r["wall_seconds"]), number(r["error_" + q]), r["value"], number(r.get("se_" + q)))
                       for r in mine if r["knob"] == knob and r["reference"] == "0" and r["status"] == "completed"]
                pts = [(t, 100.0 * e, v, None if se is None else 100.0 * se) for t, e, v, se in pts if t and e is not None]
                if not pts:
                    continue
                marker = MARKERS[n % len(MARKERS)]
                line, = ax.plot([p[0] for p in pts], [max(p[1], FLOOR) for p in pts], "-", marker=marker, label=knob,
                                markersize=6)
                colour = line.get_color()
                # Hollow: the error is within twice its standard error over the seeds (not told from zero).
                for t, e, v, se in pts:
                    if se is not None and e <= 2.0 * se:
                        ax.plot([t], [max(e, FLOOR)], marker=marker, markersize=6, markerfacecolor="white", color=colour)
                for t, e, v, _ in pts:
                    if e > FLOOR:
                        ax.annotate(v, (t, e), textcoords="offset points", xytext=(3, 3), fontsize=7, color=colour)
            if noise.get(q) is not None:
                ax.axhspan(FLOOR, max(100.0 * noise[q], FLOOR), color="0.85", zorder=0, label="noise floor (dt 1-3 ppm longer)")
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_yscale("log")
            ax.set_xlabel("wall time per run [s] (this machine)")
            ax.set_ylabel(f"|error| of {label} [%]")
            ax.grid(True, which="both", alpha=0.3)
        axes.flat[0].legend(fontsize=8)
        where = rate if number(rate) is None else f"{rate} 1/s"
        fig.suptitle(f"What accuracy costs: {title} ({where}); error against each knob's finest value\n"
                     f"hollow: within 2 standard errors over the seeds; on the floor ({FLOOR:g} %): identical results",
                     fontsize=10)
        fig.tight_layout()
        stem = os.path.join(out_dir, f"study-{rate}")
        for ext in ("png", "svg"):
            fig.savefig(f"{stem}.{ext}", dpi=130 if ext == "png" else None)
        plt.close(fig)
        print(f"  {stem}.png")


if __name__ == "__main__":
    main()
