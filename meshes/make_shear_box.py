#!/usr/bin/python3
"""Writes the two halves of the virtual direct shear box (input/shearbox/) as
STL meshes of small triangles (every triangle smaller than a processor
sub-domain, as the bin's platen).

The box is square, inner side L, centred on x = y = 0, floor at z = 0; the
shear plane is at z = ZS and the halves are split there by a gap G (narrower
than a sphere, so none can leave through it):

- lower.stl: the floor and four walls from z = 0 to ZS - G/2, and a flange
  of length U at the top of the -x wall pointing to -x. The lower half moves
  along +x; the flange then slides under the part of the upper half that the
  lower half has left, so the upper specimen is never left hanging over an
  open slot (up to a displacement U).
- upper.stl: four walls from ZS + G/2 to ZTOP, and a flange of length U at
  the bottom of the +x wall pointing to +x, which covers the part of the
  lower specimen that has moved out from under the upper half.

usage: make_shear_box.py OUTDIR L ZS G ZTOP U [CELL]   (m; CELL default L/8)
"""
import math
import os
import sys

from stl import write_stl


def grid(origin, du, dv, cell):
    """Triangles of the parallelogram origin + s du + t dv (s, t in [0, 1]),
    split into cells no larger than cell; the normal is du x dv."""
    lu = math.sqrt(sum(x * x for x in du))
    lv = math.sqrt(sum(x * x for x in dv))
    nu = max(1, math.ceil(lu / cell))
    nv = max(1, math.ceil(lv / cell))

    def p(i, j):
        return tuple(origin[k] + du[k] * i / nu + dv[k] * j / nv for k in range(3))

    tris = []
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
            tris += [(a, b, c), (a, c, d)]
    return tris


def walls(h, z0, z1, cell):
    """Four walls of the square -h..h from z0 to z1, normals facing inwards."""
    dz = (0.0, 0.0, z1 - z0)
    return (grid((-h, -h, z0), (0.0, 2 * h, 0.0), dz, cell)      # x = -h, normal +x
            + grid((h, -h, z0), dz, (0.0, 2 * h, 0.0), cell)     # x = +h, normal -x
            + grid((-h, -h, z0), dz, (2 * h, 0.0, 0.0), cell)    # y = -h, normal +y
            + grid((-h, h, z0), (2 * h, 0.0, 0.0), dz, cell))    # y = +h, normal -y


def main():
    if len(sys.argv) not in (7, 8):
        sys.exit(__doc__)
    out = sys.argv[1]
    try:
        side, zs, gap, ztop, flange = (float(x) for x in sys.argv[2:7])
        cell = float(sys.argv[7]) if len(sys.argv) == 8 else side / 8
    except ValueError:
        sys.exit(f"make_shear_box.py: L ZS G ZTOP U [CELL] must be numbers (got {sys.argv[2:]})")
    if not (side > 0 and 0 < gap < zs and zs + gap < ztop and flange >= 0 and cell > 0):
        sys.exit("make_shear_box.py: need L > 0, 0 < G < ZS, ZS + G < ZTOP, U >= 0 and CELL > 0 "
                 f"(got L {side}, ZS {zs}, G {gap}, ZTOP {ztop}, U {flange}, CELL {cell})")
    h = side / 2
    zl, zu = zs - gap / 2, zs + gap / 2
    lower = grid((-h, -h, 0.0), (side, 0.0, 0.0), (0.0, side, 0.0), cell)  # floor, normal +z
    lower += walls(h, 0.0, zl, cell)
    upper = walls(h, zu, ztop, cell)
    if flange > 0:
        # lower: at the top of the -x wall, pointing -x (normal +z: the upper specimen rests on it)
        lower += grid((-h - flange, -h, zl), (flange, 0.0, 0.0), (0.0, side, 0.0), cell)
        # upper: at the bottom of the +x wall, pointing +x (normal -z: it covers the lower specimen)
        upper += grid((h, -h, zu), (0.0, side, 0.0), (flange, 0.0, 0.0), cell)
    os.makedirs(out, exist_ok=True)
    write_stl(os.path.join(out, "shear_lower.stl"), "shear_lower", lower)
    write_stl(os.path.join(out, "shear_upper.stl"), "shear_upper", upper)


if __name__ == "__main__":
    main()
