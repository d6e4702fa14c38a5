#!/usr/bin/python3
"""Time courses of free flights (free_flight_steps.csv): the aerodynamic vertical force, the
thoracic angle and the centre of mass's height and forward position, one curve per run, against
time in wingbeats of the first wingbeat's period (free_flight_wingbeats.csv).

usage: scripts/plot_freeflight.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(run_dir):
    with open(f"{run_dir}/free_flight_steps.csv") as f:
        steps = list(csv.DictReader(f))
    with open(f"{run_dir}/free_flight_wingbeats.csv") as f:
        beats = list(csv.DictReader(f))
    if not steps or not beats:
        sys.exit(f"{run_dir}: no rows in free_flight_steps.csv or free_flight_wingbeats.csv")
    period = float(beats[0]["t1_s"]) - float(beats[0]["t0_s"])
    x0, z0 = float(steps[0]["com_x_m"]), float(steps[0]["com_z_m"])
    t = [float(r["t_s"]) / period for r in steps]
    return {
        "t": t,
        "Fz": [float(r["aero_force_z_N"]) * 1e3 for r in steps],
        "pitch": [float(r["thoracic_angle_deg"]) for r in steps],
        "x": [(float(r["com_x_m"]) - x0) * 1e3 for r in steps],
        "z": [(float(r["com_z_m"]) - z0) * 1e3 for r in steps],
    }


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = argv[1]
    runs = []
    for arg in argv[2:]:
        label, _, run_dir = arg.partition("=")
        if not run_dir:
            sys.exit(f"expected LABEL=RUN_DIR, found '{arg}'")
        runs.append((label, read(run_dir)))
    fig, ax = plt.subplots(4, 1, figsize=(7.5, 9), sharex=True)
    for label, r in runs:
        ax[0].plot(r["t"], r["Fz"], label=label, lw=1)
        ax[1].plot(r["t"], r["pitch"], label=label, lw=1)
        ax[2].plot(r["t"], r["z"], label=label, lw=1)
        ax[3].plot(r["t"], r["x"], label=label, lw=1)
    ax[0].set_ylabel("aerodynamic F_z (mN)")
    ax[1].set_ylabel("thoracic angle (deg)")
    ax[2].set_ylabel("CoM height (mm)")
    ax[3].set_ylabel("CoM forward (mm)")
    ax[3].set_xlabel("t / T (first wingbeat's period)")
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"written: {out}")


if __name__ == "__main__":
    main(sys.argv)
