#!/usr/bin/python3
"""Writes the walls of the virtual triaxial cell (input/triaxial/): two side plates and the
loading platen, each centred on the origin, which the deck moves into place:

  cell_wall_x.stl   the plane x = 0, y in [-W, W], z in [0, Hw]   (the walls at -x and +x)
  cell_wall_y.stl   the plane y = 0, x in [-W, W], z in [0, Hw]   (the walls at -y and +y)
  cell_cap.stl      the plane z = 0, x and y in [-W, W]           (the cap and the platen)

W is wider than the specimen's half side, so that the side walls overlap at the corners
however far they move out (LIGGGHTS' mesh walls do not touch each other) and the cap reaches
over them. The grid keeps every triangle smaller than CELL, so that on several MPI ranks each
part of a wall is seen by the rank that holds the particles beside it.

usage: make_triaxial_cell.py OUTDIR W HW [CELL]   (m; CELL default W/6)
"""
import math
import os
import sys

from stl import write_stl


def grid(u0, u1, v0, v1, cell, point):
    """Triangles of the rectangle [u0, u1] x [v0, v1] of a plane, point(u, v) -> (x, y, z)."""
    nu = max(1, math.ceil((u1 - u0) / cell))
    nv = max(1, math.ceil((v1 - v0) / cell))
    us = [u0 + (u1 - u0) * i / nu for i in range(nu + 1)]
    vs = [v0 + (v1 - v0) * j / nv for j in range(nv + 1)]
    tris = []
    for i in range(nu):
        for j in range(nv):
            a, b = point(us[i], vs[j]), point(us[i + 1], vs[j])
            c, d = point(us[i + 1], vs[j + 1]), point(us[i], vs[j + 1])
            tris += [(a, b, c), (a, c, d)]
    return tris


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    out = sys.argv[1]
    try:
        w, hw = float(sys.argv[2]), float(sys.argv[3])
        cell = float(sys.argv[4]) if len(sys.argv) == 5 else w / 6
    except ValueError:
        sys.exit(f"make_triaxial_cell.py: W, HW and CELL must be numbers (got {sys.argv[2:]})")
    if not (w > 0 and hw > 0 and cell > 0):
        sys.exit(f"make_triaxial_cell.py: need W > 0, HW > 0 and CELL > 0 (got {sys.argv[2:]})")
    os.makedirs(out, exist_ok=True)
    write_stl(os.path.join(out, "cell_wall_x.stl"), "cell_wall_x",
              grid(-w, w, 0.0, hw, cell, lambda u, v: (0.0, u, v)))
    write_stl(os.path.join(out, "cell_wall_y.stl"), "cell_wall_y",
              grid(-w, w, 0.0, hw, cell, lambda u, v: (u, 0.0, v)))
    write_stl(os.path.join(out, "cell_cap.stl"), "cell_cap",
              grid(-w, w, -w, w, cell, lambda u, v: (u, v, 0.0)))


if __name__ == "__main__":
    main()
