#!/usr/bin/python3
"""C_v and C_h against revolution angle from CFD runs of the revolving wing (docs/studies/revolving-coarse.md).

Usage: revolving_cfd.py OUT.png DIR_AOA10 [DIR_AOA20 ...]: each DIR holds a forces.csv and a
summary.json written by `flexfly run` with aero = "cfd"; the thesis's Table 2.1 (rigid,
unsteady phase 0-180 deg) is drawn as a dashed level for each angle of attack.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

TABLE_2_1 = {10: (0.50, 0.12), 20: (0.98, 0.38), 40: (1.56, 1.22), 60: (1.44, 2.15)}


def main() -> None:
    out, dirs = sys.argv[1], [Path(d) for d in sys.argv[2:]]
    fig, (ax_v, ax_h) = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for d in dirs:
        rows = list(csv.DictReader(open(d / "forces.csv")))
        aoa = json.load(open(d / "summary.json"))["aoa_deg"]
        angle = [float(r["revolution_angle_deg"]) for r in rows]
        line = ax_v.plot(angle, [float(r["Cv"]) for r in rows], label=f"AoA {aoa:g} deg")[0]
        ax_h.plot(angle, [float(r["Ch"]) for r in rows], color=line.get_color())
        if int(aoa) in TABLE_2_1:
            cv, ch = TABLE_2_1[int(aoa)]
            ax_v.hlines(cv, 0, 180, colors=line.get_color(), linestyles="dashed", linewidth=0.8)
            ax_h.hlines(ch, 0, 180, colors=line.get_color(), linestyles="dashed", linewidth=0.8)
    for ax, name in ((ax_v, "C_v"), (ax_h, "C_h")):
        ax.set_xlabel("revolution angle (deg)")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    ax_v.legend(fontsize=8)
    fig.suptitle("Rigid revolving wing, coarse overset grids (dashed: thesis Table 2.1 averages)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
