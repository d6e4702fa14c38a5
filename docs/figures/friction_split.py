#!/usr/bin/python3
"""Where the skin friction of the revolving wing sits (docs/studies/friction-aoa10.md).

Usage: friction_split.py SURFACE.vts [CH_VISCOUS]

SURFACE.vts is a wing surface written by `flexfly run` (flow/flow_NNNNdeg_surface.vts, cell
data "wall_shear_stress"). Each wall face's friction torque about the revolution axis (global
Z through the wing base, the origin of the file's coordinates) is summed by where the face is:
the flat sides (face normal within 30 deg of the wing's normal, upper and lower apart), the
rounded leading and trailing edges (the rest, by whether the normal points along the motion or
against it) and the ends (normal within 45 deg of the span). Printed: each part's share of the
friction torque and of the wall area; with CH_VISCOUS (the friction share of C_h at that step,
column Ch_viscous of forces.csv) also each part's C_h.
"""
import math
import re
import sys


def arrays(text):
    """Name -> list of floats for every ascii DataArray of the file (points under 'Points')."""
    out = {}
    for m in re.finditer(r'<DataArray([^>]*)>(.*?)</DataArray>', text, re.S):
        name = re.search(r'Name="([^"]*)"', m.group(1))
        out[name.group(1) if name else "Points"] = [float(v) for v in m.group(2).split()]
    return out


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def principal_axis(m, guess):
    """Eigenvector of the largest eigenvalue of the symmetric 3x3 m (power iteration)."""
    v = guess
    for _ in range(200):
        v = unit([dot(m[r], v) for r in range(3)])
    return v


def main():
    text = open(sys.argv[1]).read()
    ni, _, nk = (int(v) for v in re.search(r'WholeExtent="0 (\d+) 0 (\d+) 0 (\d+)"', text).groups())
    data = arrays(text)
    pts = [data["Points"][3 * n:3 * n + 3] for n in range(len(data["Points"]) // 3)]
    tau = data["wall_shear_stress"]
    faces = []  # (centre, outward area vector, traction)
    for k in range(nk):
        row = []
        for i in range(ni):
            a, b = pts[k * (ni + 1) + i], pts[k * (ni + 1) + i + 1]
            c, d = pts[(k + 1) * (ni + 1) + i + 1], pts[(k + 1) * (ni + 1) + i]
            s = [0.5 * x for x in cross(sub(c, a), sub(d, b))]
            centre = [(a[m] + b[m] + c[m] + d[m]) / 4 for m in range(3)]
            m = k * ni + i
            row.append((centre, s, tau[3 * m:3 * m + 3]))
        # Outward (into the fluid): away from the section's centroid, on the whole.
        mid = [sum(f[0][m] for f in row) / ni for m in range(3)]
        sign = 1.0 if sum(dot(s, sub(x, mid)) for x, s, _ in row) > 0 else -1.0
        faces += [(x, [sign * v for v in s], t) for x, s, t in row]
    # The wing's normal: the dominant direction of the face normals (area weighted); its span:
    # the direction from the base to the farthest face centre.
    mat = [[sum(s[r] * s[c] / math.sqrt(dot(s, s)) for _, s, _ in faces) for c in range(3)] for r in range(3)]
    normal = principal_axis(mat, [0.0, 0.0, 1.0])
    span = unit(max((f[0] for f in faces), key=lambda x: dot(x, x)))
    parts = {}
    for centre, s, t in faces:
        area = math.sqrt(dot(s, s))
        n = [x / area for x in s]
        motion = unit(cross([0.0, 0.0, 1.0], centre))  # the wall's direction of motion
        if abs(dot(n, span)) > math.cos(math.radians(45)):
            part = "ends"
        elif abs(dot(n, normal)) > math.cos(math.radians(30)):
            part = "flat side A" if dot(n, normal) > 0 else "flat side B"
        else:
            part = "leading edge" if dot(n, motion) > 0 else "trailing edge"
        force = [x * area for x in t]
        torque = -cross(centre, force)[2]  # about the axis, positive against the motion
        acc = parts.setdefault(part, [0.0, 0.0])
        acc[0] += torque
        acc[1] += area
    total = sum(v[0] for v in parts.values())
    area = sum(v[1] for v in parts.values())
    scale = float(sys.argv[2]) / total if len(sys.argv) > 2 else None
    print(f"{'part':14s} {'friction torque':>16s} {'area':>7s}" + ("  C_h friction" if scale else ""))
    for name in sorted(parts):
        q, a = parts[name]
        line = f"{name:14s} {100 * q / total:15.1f}% {100 * a / area:6.1f}%"
        print(line + (f"  {q * scale:.4f}" if scale else ""))


if __name__ == "__main__":
    main()
