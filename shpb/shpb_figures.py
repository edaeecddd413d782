"""The SHPB's own figures for `kolsky report` (analysis/report/kolsky_report.py loads this file for
each SHPB run): the gauge signals of both bars and the equilibrium R(t) of the reduction."""
import h5py
import matplotlib.pyplot as plt
import numpy as np


def figures(run, out_dir, name, written, save):
    with h5py.File(run["path"], "r") as f:
        if "shpb/reduced" not in f:
            return
        g = f["shpb/gauges"]
        t, ei, et = g["time"][()], g["incident_strain"][()], g["transmitted_strain"][()]
        red = f["shpb/reduced"]
        tr, R = red["time"][()], red["R"][()]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=False)
    a1.plot(1e6 * t, 1e6 * ei, label="incident bar gauge")
    a1.plot(1e6 * t, 1e6 * et, label="transmitted bar gauge")
    a1.set_xlabel("time [us]")
    a1.set_ylabel("strain [1e-6], compression +")
    a1.set_title(f"SHPB gauge signals, {run['label']}", fontsize=9)
    a1.grid(alpha=0.3)
    a1.legend(fontsize=8)
    a2.plot(1e6 * tr, R, color="tab:purple")
    a2.axhline(0.05, color="0.5", ls="--", lw=0.8, label="equilibrium criterion R = 0.05")
    a2.set_xlabel("time at the specimen faces [us]")
    a2.set_ylabel("R(t) = 2 |F_in - F_tr| / (F_in + F_tr) [-]")
    a2.set_ylim(0, min(2.0, max(0.2, float(np.nanmax(R)) if len(R) else 1.0)))
    a2.grid(alpha=0.3)
    a2.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, f"shpb_{name}", written)
