#!/usr/bin/python3
"""Parametric generator of the paper's four tillage tools at 1:3 scale (Fig. 3):
cultivator tine, chisel subsoiler, knife subsoiler and combined subsoiler
(the chisel subsoiler with a lateral cutting knife). Writes <tool>.stl and
tools.json (the parameters and the derived sizes) next to this script.

Coordinates (m): travel along +x, z up, the soil surface at z = 0, the tool's
centre plane y = 0, the point's tip at x = 0, z = -depth. Each part is a
closed, outward-oriented prism (a side profile extruded across the width);
a tool is the union of its parts. docs/tools.md gives the defaults' sources.

usage: meshes/make_tools.py [--scale S] [tool ...]
"""
import argparse
import json
import math
import os
import sys

from stl import write_stl

HERE = os.path.dirname(os.path.abspath(__file__))

# Defaults at 1:3 scale (full-size values / 3), m and degrees.
TOOLS = {
    "cultivator": {  # rigid cultivator tine with a narrow shovel
        "depth": 0.10, "rake_angle": 45.0, "point_length": 0.040, "point_width": 0.017,
        "point_thickness": 0.008, "shank_width": 0.010, "shank_chord": 0.020, "height_above": 0.08,
    },
    "chisel": {  # straight-shank chisel subsoiler with a narrow chisel point
        "depth": 0.18, "rake_angle": 25.0, "point_length": 0.030, "point_width": 0.020,
        "point_thickness": 0.008, "shank_width": 0.010, "shank_chord": 0.030, "height_above": 0.08,
    },
    "knife": {  # knife subsoiler: narrow blade, steeper cutting angle, long edge
        "depth": 0.18, "rake_angle": 45.0, "point_length": 0.060, "point_width": 0.008,
        "point_thickness": 0.008, "shank_width": 0.008, "shank_chord": 0.030, "height_above": 0.08,
    },
    # the knife as wide as the chisel (its point and shank widths), its rake and edge kept: a
    # targeted experiment's tool, so that knife and chisel differ in their points only (rake and
    # length), as the paper's comparison of their cutting angles implies (docs/tillage.md)
    "knife-wide": {
        "depth": 0.18, "rake_angle": 45.0, "point_length": 0.060, "point_width": 0.020,
        "point_thickness": 0.008, "shank_width": 0.010, "shank_chord": 0.030, "height_above": 0.08,
    },
    "combined": {  # the chisel subsoiler with a lateral cutting knife (two wings)
        "depth": 0.18, "rake_angle": 25.0, "point_length": 0.030, "point_width": 0.020,
        "point_thickness": 0.008, "shank_width": 0.010, "shank_chord": 0.030, "height_above": 0.08,
        "knife_height": 0.07, "knife_span": 0.15, "knife_chord": 0.030, "knife_thickness": 0.004,
        "knife_angle": 20.0,
    },
}


def polygon_area(poly):
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1]
                     for i in range(len(poly)))


def ear_clip(poly):
    """Triangulates a simple counter-clockwise polygon (list of (u, v))."""
    idx = list(range(len(poly)))
    tris = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def inside(p, a, b, c):
        return cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0

    while len(idx) > 3:
        for k in range(len(idx)):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 1e-15:
                continue
            if any(inside(poly[j], a, b, c) for j in idx if j not in (i0, i1, i2)):
                continue
            tris.append((i0, i1, i2))
            idx.pop(k)
            break
        else:
            raise ValueError("polygon is not simple")
    tris.append(tuple(idx))
    return tris


def extrude_xz(profile, y0, y1):
    """Closed prism: a polygon in the x-z plane extruded from y = y0 to y = y1."""
    if polygon_area(profile) < 0:
        profile = profile[::-1]
    tris = []
    for a, b, c in ear_clip(profile):
        pa, pb, pc = profile[a], profile[b], profile[c]
        tris.append(((pa[0], y0, pa[1]), (pb[0], y0, pb[1]), (pc[0], y0, pc[1])))
        tris.append(((pa[0], y1, pa[1]), (pc[0], y1, pc[1]), (pb[0], y1, pb[1])))
    n = len(profile)
    for i in range(n):
        p, q = profile[i], profile[(i + 1) % n]
        a, b = (p[0], y0, p[1]), (q[0], y0, q[1])
        c, d = (q[0], y1, q[1]), (p[0], y1, p[1])
        tris.append((a, d, c))
        tris.append((a, c, b))
    return fix_orientation(tris)


def signed_volume(tris):
    return sum((a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) for a, b, c in tris) / 6.0


def fix_orientation(tris):
    """Flips a closed shell whose normals point inwards."""
    if signed_volume(tris) < 0:
        return [(a, c, b) for a, b, c in tris]
    return tris


def point_and_shank(p):
    """The chisel-type point (wide) and the shank (narrow) above it."""
    d, a = p["depth"], math.radians(p["rake_angle"])
    lp, tp = p["point_length"], p["point_thickness"]
    # point: a plate inclined at the rake angle, its lower front corner the tip
    tip = (0.0, -d)
    top_front = (-lp * math.cos(a), -d + lp * math.sin(a))
    back = tp / math.sin(a)  # horizontal thickness of the inclined plate
    point = [tip, top_front, (top_front[0] - back, top_front[1]), (tip[0] - back, -d)]
    # shank: from the top of the point to height_above, chord c behind the point's top
    x_front = top_front[0] + 0.2 * p["shank_chord"]
    z_low = -d + 0.5 * lp * math.sin(a)
    shank = [(x_front, z_low), (x_front, p["height_above"]),
             (x_front - p["shank_chord"], p["height_above"]), (x_front - p["shank_chord"], z_low)]
    wp, ws = p["point_width"] / 2, p["shank_width"] / 2
    return extrude_xz(point, -wp, wp) + extrude_xz(shank, -ws, ws)


def lateral_knife(p):
    """Two wings (one blade across the shank) at knife_height above the point."""
    a = math.radians(p["knife_angle"])
    z0 = -p["depth"] + p["knife_height"]
    c, t = p["knife_chord"], p["knife_thickness"]
    x0 = -p["point_length"] * math.cos(math.radians(p["rake_angle"])) + 0.2 * p["shank_chord"]
    # blade section in x-z: leading edge at x0, rising backwards at knife_angle
    sec = [(x0, z0), (x0 - c * math.cos(a), z0 + c * math.sin(a)),
           (x0 - c * math.cos(a), z0 + c * math.sin(a) + t), (x0, z0 + t)]
    s = p["knife_span"] / 2
    return extrude_xz(sec, -s, s)


def build(name, p):
    tris = point_and_shank(p)
    if name == "combined":
        tris += lateral_knife(p)
    return tris


def bounding_box(tris):
    pts = [v for t in tris for v in t]
    return [[min(v[k] for v in pts) for k in range(3)], [max(v[k] for v in pts) for k in range(3)]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tools", nargs="*", default=list(TOOLS))
    ap.add_argument("--out", default=HERE)
    args = ap.parse_args()
    info = {}
    for name in args.tools:
        if name not in TOOLS:
            sys.exit(f"make_tools: unknown tool '{name}' (known: {', '.join(TOOLS)})")
        p = TOOLS[name]
        tris = build(name, p)
        write_stl(os.path.join(args.out, f"{name}.stl"), name, tris)
        lo, hi = bounding_box(tris)
        working_width = p["knife_span"] if name == "combined" else p["point_width"]
        info[name] = {"parameters": p, "triangles": len(tris), "bounding_box_m": [lo, hi],
                      "working_width_m": working_width, "working_depth_m": p["depth"]}
        print(f"{name}: {len(tris)} triangles, box {lo} .. {hi}")
    with open(os.path.join(args.out, "tools.json"), "w", encoding="utf-8") as f:
        json.dump(info, f, indent=1)


if __name__ == "__main__":
    main()
