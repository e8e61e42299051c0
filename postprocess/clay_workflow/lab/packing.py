"""Mean coordination number of a prepared specimen or bed from the dump that
input/common/packing.liggghts writes (id radius x y z): the number of spheres
each sphere overlaps, over all spheres and over those whose centres lie in a
box (the measuring region of the deck). Prints one line; --json for a dict.

usage: packing.py PACKING.txt.dump [--box XLO XHI YLO YHI ZLO ZHI] [--json]
"""
import json
import os

import numpy as np
from scipy.spatial import cKDTree

from ..io.cli import Parser, refuse, run_main

TOOL = "packing"


def read_dump(path):
    """(ids, radii, positions) of a LIGGGHTS text dump with columns id radius x y z."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: missing (written by input/common/packing.liggghts)")
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    cols = lines[start - 1].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    if data.size == 0:
        raise ValueError(f"{path}: no spheres")
    col = {name: k for k, name in enumerate(cols)}
    return data[:, col["id"]], data[:, col["radius"]], data[:, [col["x"], col["y"], col["z"]]]


def coordination(radius, pos, inside=None):
    """Contacts per sphere (overlap > 0), mean over all spheres and over 'inside'."""
    tree = cKDTree(pos)
    pairs = tree.query_pairs(2 * radius.max(), output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    touching = np.linalg.norm(pos[i] - pos[j], axis=1) < radius[i] + radius[j]
    count = np.bincount(i[touching], minlength=len(radius)) + np.bincount(j[touching], minlength=len(radius))
    mean_all = float(count.mean())
    mean_in = float(count[inside].mean()) if inside is not None and inside.any() else mean_all
    return mean_all, mean_in


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0])
    ap.add_argument("dump", help="a LIGGGHTS text dump with the columns id radius x y z")
    ap.add_argument("--box", type=float, nargs=6, metavar=("XLO", "XHI", "YLO", "YHI", "ZLO", "ZHI"),
                    help="the region, m, whose spheres' mean coordination is given beside all of them")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if a.box and not all(lo < hi for lo, hi in zip(a.box[0::2], a.box[1::2])):
        refuse(TOOL, "--box", " ".join(f"{v:g}" for v in a.box), "each LO must be below its HI")
    try:
        _, radius, pos = read_dump(a.dump)
    except (FileNotFoundError, ValueError, KeyError, StopIteration) as e:
        refuse(TOOL, "dump", a.dump, "not a LIGGGHTS text dump with the columns id radius x y z "
                                     f"({e or 'no ITEM: ATOMS line'})")
    inside = None
    if a.box:
        lo, hi = np.array(a.box[0::2]), np.array(a.box[1::2])
        inside = np.all((pos >= lo) & (pos <= hi), axis=1)
    mean_all, mean_in = coordination(radius, pos, inside)
    result = {"spheres": int(len(radius)), "coordination_all": mean_all, "coordination_region": mean_in}
    print(json.dumps(result) if a.json else
          f"{len(radius)} spheres: mean coordination number {mean_all:.3f} (all), {mean_in:.3f} (region)")
    return 0
