#!/usr/bin/python3
"""Writes the soil bin's compaction platen: the rectangle x0..x1, y0..y1 in the
plane z = 0, facing down (-z, onto the soil), as a grid of small triangles.
The grid keeps every triangle smaller than a processor sub-domain, so that on
several MPI ranks each part of the plate is seen by the rank that holds the
particles under it (input/soilbin/compact.liggghts writes one per bin).

usage: make_bin_platen.py OUT.stl X0 X1 Y0 Y1 [CELL]   (m; CELL default 0.025)
"""
import math
import os
import sys

from stl import write_stl


def plate_down(x0, x1, y0, y1, cell):
    """Triangles of the plate, counter-clockwise seen from below (normal -z)."""
    nx = max(1, math.ceil((x1 - x0) / cell))
    ny = max(1, math.ceil((y1 - y0) / cell))
    xs = [x0 + (x1 - x0) * i / nx for i in range(nx + 1)]
    ys = [y0 + (y1 - y0) * j / ny for j in range(ny + 1)]
    tris = []
    for i in range(nx):
        for j in range(ny):
            a, b = (xs[i], ys[j], 0.0), (xs[i + 1], ys[j], 0.0)
            c, d = (xs[i + 1], ys[j + 1], 0.0), (xs[i], ys[j + 1], 0.0)
            tris += [(a, c, b), (a, d, c)]
    return tris


def main():
    if len(sys.argv) not in (6, 7):
        sys.exit(__doc__)
    out = sys.argv[1]
    x0, x1, y0, y1 = map(float, sys.argv[2:6])
    cell = float(sys.argv[6]) if len(sys.argv) == 7 else 0.025
    if not (x1 > x0 and y1 > y0 and cell > 0):
        sys.exit(f"make_bin_platen.py: need X1 > X0, Y1 > Y0 and CELL > 0 (got {sys.argv[2:]})")
    # the first file a soil bin deck writes to ${out}: a new output folder is made here
    # (LIGGGHTS' shell mkdir has no -p)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    write_stl(out, "bin_platen", plate_down(x0, x1, y0, y1, cell))


if __name__ == "__main__":
    main()
