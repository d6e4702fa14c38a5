#!/usr/bin/python3
"""Grid convergence of the rigid revolving wing (docs/studies/grid-convergence.md).

Usage: grid_convergence.py OUT.png COARSE_DIR MEDIUM_DIR FINE_DIR

Each DIR holds forces.csv and summary.json of `flexfly run` with aero = "cfd" on one grid level
(same case otherwise). Prints, over the revolution-angle range that all three runs cover (the
unsteady phase 0-180 deg when they are complete): time-averaged C_v and C_h per grid, the
relative changes coarse -> medium -> fine, and the observed order and fine-grid convergence
index of Celik et al. (2008), "Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130, 078001 (Eqs. 1-4, safety factor 1.25),
with the representative cell size h = (1 / cells)^(1/3). Plots C_v and C_h against angle.
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(d: Path):
    rows = list(csv.DictReader(open(d / "forces.csv")))
    s = json.load(open(d / "summary.json")) if (d / "summary.json").exists() else {}
    return rows, s


def average(rows, key, a0, a1):
    """Time average (trapezoid) of rows[key] over revolution angles a0..a1 (deg)."""
    pts = [(float(r["t_s"]), float(r[key])) for r in rows if a0 <= float(r["revolution_angle_deg"]) <= a1]
    area = sum(0.5 * (v0 + v1) * (t1 - t0) for (t0, v0), (t1, v1) in zip(pts, pts[1:]))
    return area / (pts[-1][0] - pts[0][0])


def celik(f1, f2, f3, h1, h2, h3):
    """Observed order p and GCI_fine (Celik et al. 2008); 1 fine, 3 coarse."""
    r21, r32 = h2 / h1, h3 / h2
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return float("nan"), float("nan")
    s = math.copysign(1.0, e32 / e21)
    p = 2.0
    for _ in range(200):  # fixed-point iteration of Eq. 3
        q = math.log((r21**p - s) / (r32**p - s))
        p_new = abs(math.log(abs(e32 / e21)) + q) / math.log(r21)
        if abs(p_new - p) < 1e-10:
            break
        p = p_new
    gci = 1.25 * abs(e21 / f1) / (r21**p - 1)
    return p, gci


def main() -> None:
    out, dirs = sys.argv[1], [Path(d) for d in sys.argv[2:5]]
    names = ["coarse", "medium", "fine"]
    data = [load(d) for d in dirs]
    a1 = min(180.0, min(float(rows[-1]["revolution_angle_deg"]) for rows, _ in data))
    cells = []
    for rows, s in data:
        c = s.get("cells", {})
        cells.append(c.get("wing", 0) + c.get("background", 0))
    print(f"time averages over 0 - {a1:.1f} deg (all three runs)")
    result = {}
    for key in ("Cv", "Ch"):
        f = [average(rows, key, 0.0, a1) for rows, _ in data]
        result[key] = f
        line = ", ".join(f"{n} {v:.4f}" for n, v in zip(names, f))
        print(f"  {key}: {line}; coarse->medium {100 * (f[1] - f[0]) / f[1]:+.2f} %, "
              f"medium->fine {100 * (f[2] - f[1]) / f[2]:+.2f} %")
        if all(cells):
            h = [(1.0 / n) ** (1.0 / 3.0) for n in cells]
            p, gci = celik(f[2], f[1], f[0], h[2], h[1], h[0])
            print(f"    observed order {p:.2f}, GCI_fine {100 * gci:.2f} % (cells {cells})")
            if abs(f[2] - f[1]) >= abs(f[1] - f[0]):
                print("    the change does not shrink with refinement: outside the asymptotic range, "
                      "so the order and GCI above mean nothing")
    fig, (ax_v, ax_h) = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for (rows, _), n in zip(data, names):
        ang = [float(r["revolution_angle_deg"]) for r in rows]
        ax_v.plot(ang, [float(r["Cv"]) for r in rows], label=n)
        ax_h.plot(ang, [float(r["Ch"]) for r in rows], label=n)
    for ax, name in ((ax_v, "C_v"), (ax_h, "C_h")):
        ax.hlines(1.56 if name == "C_v" else 1.22, 0, 180, colors="k", linestyles="dashed", linewidth=0.8)
        ax.set_xlabel("revolution angle (deg)")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    ax_v.legend(fontsize=8)
    fig.suptitle("Rigid revolving wing, AoA 40 deg, three grids (dashed: thesis Table 2.1)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
