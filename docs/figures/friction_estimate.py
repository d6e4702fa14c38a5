#!/usr/bin/python3
"""Laminar flat-plate estimate of the skin-friction share of C_h for the revolving wing
(docs/studies/friction-aoa10.md).

Usage: friction_estimate.py [RE]   (default RE = 6432.7, the case's Omega R c_m / nu)

Each chord section at radius r is taken as a flat plate at zero incidence in a steady stream
U = Omega r: Blasius's mean friction coefficient C_f = 1.328 / sqrt(Re_c) on both sides, with
the local Re_c = RE (r / R) (c(r) / c_m). The torque about the axis, normalised like C_h
(2 Q / (rho Omega^2 S3), S3 = int c r^3 dr), is

    C_h,friction = (2 / S3) int c(r) r^3 * 1.328 / sqrt(Re_c(r)) dr.

The planform is the hawkmoth outline of data/hawkmoth_wing.toml (case "hawkmoth2"), its root
at the revolution axis as in the CFD case. An estimate, not a check: the revolving wing has
spanwise flow, a leading-edge vortex and, in the unsteady phase, a boundary layer still growing.
"""
import math
import sys
import tomllib
from pathlib import Path

BLASIUS = 1.328  # mean friction coefficient times sqrt(Re) of a laminar flat plate, one side


def outline(case, n=4000):
    a, b = case["a"], case["b"]
    pts = []
    for m in range(n):
        th = 2 * math.pi * m / n
        rad = case["a0"] / 2 + sum(a[i] * math.cos((i + 1) * th) + b[i] * math.sin((i + 1) * th)
                                   for i in range(len(a)))
        pts.append((case["xc"] - rad * math.cos(th), case["yc"] - rad * math.sin(th)))
    return pts


def chord(pts, y):
    xs = sorted(x1 + (y - y1) / (y2 - y1) * (x2 - x1)
                for (x1, y1), (x2, y2) in zip(pts, pts[1:] + pts[:1]) if (y1 - y) * (y2 - y) < 0)
    return sum(xs[k + 1] - xs[k] for k in range(0, len(xs) - 1, 2))


def main():
    re = float(sys.argv[1]) if len(sys.argv) > 1 else 6432.7
    data = Path(__file__).resolve().parents[2] / "data" / "hawkmoth_wing.toml"
    pts = outline(tomllib.loads(data.read_text())["hawkmoth2"])
    span = max(y for _, y in pts)
    m = 2000
    dy = span / m
    ys = [(j + 0.5) * dy for j in range(m)]
    cs = [chord(pts, y) for y in ys]
    c_mean = sum(cs) * dy / span
    s3 = sum(c * y**3 for c, y in zip(cs, ys)) * dy
    friction = sum(c * y**3 * BLASIUS / math.sqrt(re * (y / span) * (c / c_mean))
                   for c, y in zip(cs, ys) if c > 0) * dy
    print(f"hawkmoth planform: c_m = {c_mean / span:.4f} R; Re = {re:g}: "
          f"laminar flat-plate friction C_h = {2 * friction / s3:.4f}")


if __name__ == "__main__":
    main()
