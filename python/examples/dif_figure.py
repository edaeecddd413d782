"""From a scene to its DIF figure: the small concrete under a platen at three strain rates, its DIF
against fib MC2010, hollow where a strength is apparent (wave dominated). Usage: dif_figure.py [SCENE] [OUTPUT_DIR]"""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import kolsky

scene = kolsky.Scene(sys.argv[1] if len(sys.argv) > 1 else "cases/compression/small-2d.toml")
out = sys.argv[2] if len(sys.argv) > 2 else "out/python-dif"
runs = [scene.set(platen__strain_rate=f"{rate} 1/s").run(f"{out}/rate-{rate}", progress=False) for rate in (1, 10, 100)]
table = kolsky.dif(runs)  # against the slowest run
plt.semilogx(table.rate_per_s, table.mc2010, "s--", label="fib MC2010")
plt.semilogx(table.rate_per_s, table.dif, "-", color="C0")
for apparent, rows in table.groupby("apparent"):
    plt.plot(rows.rate_per_s, rows.dif, "o", color="C0", mfc="none" if apparent else "C0", label="Kolsky" + " (apparent)" * apparent)
plt.xlabel("strain rate [1/s]"), plt.ylabel("DIF"), plt.legend(), plt.savefig(f"{out}/dif.png", dpi=120)
print(table[["rate_per_s", "strength_Pa", "dif", "mc2010", "apparent_reason"]])
