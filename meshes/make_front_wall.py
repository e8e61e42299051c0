#!/usr/bin/python3
"""Writes the soil bin's front wall with a slot for the tool: the plane x = 0
from y = 0 to W and z = 0 to H, minus the slot the tool enters by (its width
plus a margin on each side, from below the tip to the top). Keeping the rest
of the face supported stops the soil beside the tool from slumping out of
the open face (input/tillage/pull.liggghts writes one per case).

usage: make_front_wall.py OUT.stl W H SLOT_Y0 SLOT_Y1 SLOT_ZLOW
"""
import sys

from stl import write_stl


def rect_x0(y0, y1, z0, z1):
    """Two triangles of the rectangle at x = 0, normal +x (into the bin)."""
    a, b, c, d = (0.0, y0, z0), (0.0, y1, z0), (0.0, y1, z1), (0.0, y0, z1)
    return [(a, b, c), (a, c, d)]


def main():
    out, W, H, s0, s1, zl = sys.argv[1], *map(float, sys.argv[2:7])
    s0, s1, zl = max(s0, 0.0), min(s1, W), max(zl, 0.0)
    tris = []
    if s0 > 0:
        tris += rect_x0(0.0, s0, 0.0, H)
    if s1 < W:
        tris += rect_x0(s1, W, 0.0, H)
    if zl > 0:
        tris += rect_x0(s0, s1, 0.0, zl)
    write_stl(out, "front_wall", tris)


if __name__ == "__main__":
    main()
