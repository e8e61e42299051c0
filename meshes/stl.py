"""Small helpers to write ASCII STL files (shared by the mesh generators)."""
import math


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def write_stl(path, name, triangles):
    """triangles: list of (a, b, c) vertex triples, counter-clockwise seen from outside."""
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"solid {name}\n")
        for a, b, c in triangles:
            n = normal(a, b, c)
            f.write(f" facet normal {n[0]:.6g} {n[1]:.6g} {n[2]:.6g}\n  outer loop\n")
            for p in (a, b, c):
                f.write(f"   vertex {p[0]:.6g} {p[1]:.6g} {p[2]:.6g}\n")
            f.write("  endloop\n endfacet\n")
        f.write(f"endsolid {name}\n")


def read_stl(path):
    """Returns the triangles of an ASCII STL file."""
    tris, cur = [], []
    for line in open(path, encoding="utf-8"):
        w = line.split()
        if w and w[0] == "vertex":
            cur.append(tuple(float(x) for x in w[1:4]))
            if len(cur) == 3:
                tris.append(tuple(cur))
                cur = []
    return tris


def square_plate(half, z=0.0, up=True):
    """Two triangles of a square plate in the plane z, normal +z (up) or -z."""
    a, b, c, d = (-half, -half, z), (half, -half, z), (half, half, z), (-half, half, z)
    if up:
        return [(a, b, c), (a, c, d)]
    return [(a, c, b), (a, d, c)]
