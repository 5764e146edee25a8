#!/usr/bin/env python3
"""Writes a closed Wigley hull as an OBJ mesh for towsim's `hull.shape: mesh`.

The Wigley hull's half-breadth below the design waterline is
    y(x, z) = B/2 (1 - (2x/L)^2) (1 - (z/T)^2),   -L/2 <= x <= L/2, -T <= z <= 0,
(z from the design waterline, up), so its displacement at the design draft is (4/9) L B T.
Above the waterline the sides are vertical up to the deck at freeboard F. Ends and keel are
knife edges: the port and starboard sides meet there, so the mesh is closed once vertices are
joined by position, with outward normals. Coordinates are written in the body frame
(x forward, y to port, z up, metres) with the origin `--cg-above-waterline` above the design
waterline, as towsim expects (the body origin is the CG).

    python3 scripts/make-wigley-hull.py --out models/hulls/wigley_9m.obj
"""
import argparse


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--length", type=float, default=9.0)
    ap.add_argument("--beam", type=float, default=2.0)
    ap.add_argument("--draft", type=float, default=0.5)
    ap.add_argument("--freeboard", type=float, default=0.7)
    ap.add_argument("--cg-above-waterline", type=float, default=0.3)
    ap.add_argument("--nx", type=int, default=80, help="panels along the length")
    ap.add_argument("--nz", type=int, default=20, help="panels over the draft")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    L, B, T, F, zg = a.length, a.beam, a.draft, a.freeboard, a.cg_above_waterline

    xs = [-L / 2 + L * i / a.nx for i in range(a.nx + 1)]
    zs = [-T + T * j / a.nz for j in range(a.nz + 1)] + [F]  # keel .. waterline, then the deck

    def half_breadth(x, z):
        zz = min(z, 0.0)  # wall-sided above the waterline
        return B / 2 * (1 - (2 * x / L) ** 2) * (1 - (zz / T) ** 2)

    verts, index = [], {}

    def vertex(x, y, z):
        key = (round(x, 12), round(y, 12), round(z, 12))
        if key not in index:
            index[key] = len(verts) + 1
            verts.append(key)
        return index[key]

    tris = []

    def tri(p, q, r):
        if len({p, q, r}) < 3:  # knife edges make some quads triangles
            return
        if all(verts[k - 1][1] == 0.0 for k in (p, q, r)):
            return  # in the centre plane (at the bow and stern foot): both sides would add it
        tris.append((p, q, r))

    for side in (1, -1):  # port, then starboard (mirrored: the winding flips)
        grid = [[vertex(x, side * half_breadth(x, z), z - zg) for z in zs] for x in xs]
        for i in range(a.nx):
            for j in range(len(zs) - 1):
                p, q, r, s = grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]
                if side > 0:  # outward (+y) for x forward, z up: p, s, r then p, r, q
                    tri(p, s, r)
                    tri(p, r, q)
                else:
                    tri(p, q, r)
                    tri(p, r, s)
    # The deck, between the two sides' top edges, facing up.
    top = len(zs) - 1
    for i in range(a.nx):
        x0, x1 = xs[i], xs[i + 1]
        p0, p1 = vertex(x0, half_breadth(x0, F), F - zg), vertex(x1, half_breadth(x1, F), F - zg)
        s0, s1 = vertex(x0, -half_breadth(x0, F), F - zg), vertex(x1, -half_breadth(x1, F), F - zg)
        tri(s0, s1, p1)
        tri(s0, p1, p0)
    del top

    with open(a.out, "w") as f:
        f.write("# Wigley hull, written by scripts/make-wigley-hull.py: L = %g m, B = %g m, T = %g m,\n"
                "# freeboard %g m, body origin %g m above the design waterline. Body frame: x forward,\n"
                "# y to port, z up; metres. Displacement at the design draft (4/9) L B T = %.6g m^3.\n"
                % (L, B, T, F, zg, 4.0 / 9.0 * L * B * T))
        f.write("o wigley_hull\n")
        for v in verts:
            f.write("v %.9g %.9g %.9g\n" % v)
        for t in tris:
            f.write("f %d %d %d\n" % t)


if __name__ == "__main__":
    main()
