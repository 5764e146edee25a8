#!/usr/bin/env python3
"""Writes the wetted surface of the reference box hull as a NEMOH v2 mesh file.

Only the half hull y >= 0 is written (NEMOH's xOz symmetry flag is set, NEMOH mirrors it):
the bottom z = -T, the side y = B/2 and the two ends x = +-L/2, up to z = 0, split into
quadrilaterals, nx along the length, ny across the *full* beam (even), nz over the draft.
GRADING (default 1) blends uniform (0) and cosine (1) spacing, which makes the panels finer
towards the hull's edges (bilge, ends, waterline), where the flow is singular: with uniform
panels sway, roll and surge converge far more slowly. Normals point out of the body
into the fluid, as NEMOH expects: NEMOH takes (P2 - P1) x (P4 - P2), so the vertices go
anticlockwise seen from the fluid. Prints "points panels full_hull_panels" (the first two go
into Nemoh.cal).

    python3 make-box-mesh.py NX NY NZ OUT.dat [GRADING]     e.g. 72 24 6 -> 2880 panels
"""
import math
import sys

import box


def main():
    nx, ny, nz, out = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    c = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0

    def grade(p0, e, s):
        """Fraction s of edge e (from corner p0) mapped to a blend (weight c) of uniform and
        cosine spacing; an edge across the half beam (it starts on the centreline, y = 0) is
        only refined towards the bilge, y = B/2."""
        if e[1] and p0[1] == 0:
            return (1 - c) * s + c * math.sin(math.pi * s / 2)
        return (1 - c) * s + c * (1 - math.cos(math.pi * s)) / 2

    if ny % 2:
        sys.exit("ny (across the full beam) must be even")
    a, b, t = box.L / 2, box.B / 2, box.T
    # Faces as (corner, edge u, divisions, edge v, divisions) with u x v along the outward normal.
    faces = [
        ((-a, 0, -t), (0, b, 0), ny // 2, (2 * a, 0, 0), nx),   # bottom, normal -z
        ((-a, b, -t), (0, 0, t), nz, (2 * a, 0, 0), nx),        # side y = B/2, normal +y
        ((a, 0, -t), (0, b, 0), ny // 2, (0, 0, t), nz),        # bow, normal +x
        ((-a, 0, -t), (0, 0, t), nz, (0, b, 0), ny // 2),       # stern, normal -x
    ]
    index, points, panels = {}, [], []

    def point(p0, u, i, nu, v, j, nv):
        su, sv = grade(p0, u, i / nu), grade(p0, v, j / nv)
        xyz = tuple(p0[k] + u[k] * su + v[k] * sv for k in range(3))
        key = tuple(round(q, 9) for q in xyz)
        if key not in index:
            points.append(xyz)
            index[key] = len(points)
        return index[key]

    for p0, u, nu, v, nv in faces:
        for i in range(nu):
            for j in range(nv):
                panels.append([point(p0, u, i + di, nu, v, j + dj, nv)
                               for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1))])
    with open(out, "w") as f:
        f.write("2 1\n")   # 2, then 1 = symmetric about xOz
        for n, (x, y, z) in enumerate(points, 1):
            f.write(f"{n} {x:.9f} {y:.9f} {z:.9f}\n")
        f.write("0 0. 0. 0.\n")
        for p in panels:
            f.write(" ".join(map(str, p)) + "\n")
        f.write("0 0 0 0\n")
    print(len(points), len(panels), 2 * len(panels))


if __name__ == "__main__":
    main()
