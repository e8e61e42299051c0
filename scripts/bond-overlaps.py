#!/usr/bin/python3
"""How strong the bonds of a bed are in a box: the bonded contacts' largest overlap over
their D_eq (F_coh = k_c delta_max, eq. 6) from dumps of scripts/bond-overlaps.liggghts, for
a bed before and after a pull (docs/results/calibration-shear/README.md: ahead of the tool).

  scripts/bond-overlaps.py XLO XHI YLO YHI ZLO ZHI DUMP [DUMP ...]

The box (m) holds a contact when the midpoint of its two centres is inside. One line per dump:
contacts, bonded, broken, the median, mean and 90th percentile of delta_max/D_eq of the
bonded ones, and their summed delta_max (m, in proportion to their summed bond strength)."""
import os
import sys

import numpy as np


def fail(argument, value, allowed):
    print(f"bond-overlaps.py: {argument} = {value}: {allowed}", file=sys.stderr)
    sys.exit(2)


def load(path):
    lines = open(path, encoding="utf-8").read().splitlines()
    if len(lines) < 9 or not lines[2].startswith("ITEM: NUMBER OF ENTRIES"):
        fail("DUMP", path, "is no local dump of scripts/bond-overlaps.liggghts")
    n = int(lines[3])
    return np.array([[float(v) for v in line.split()] for line in lines[9:9 + n]]).reshape(-1, 13)


def main(argv):
    if len(argv) < 7:
        fail("arguments", " ".join(argv) or "(none)", "usage: bond-overlaps.py XLO XHI YLO YHI ZLO ZHI DUMP ...")
    try:
        box = [float(v) for v in argv[:6]]
    except ValueError:
        fail("box", " ".join(argv[:6]), "six numbers, m")
    if not all(lo < hi for lo, hi in zip(box[0::2], box[1::2])):
        fail("box", " ".join(argv[:6]), "each LO must be below its HI")
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    for path in argv[6:]:
        if not os.path.isfile(path):
            fail("DUMP", path, "no such file")
    for path in argv[6:]:
        d = load(path)
        mid = 0.5 * (d[:, 0:3] + d[:, 3:6])
        inside = np.all((mid >= lo) & (mid <= hi), axis=1)
        deq = np.linalg.norm(d[:, 0:3] - d[:, 3:6], axis=1) + d[:, 12]
        eps = d[:, 7] / deq
        state = d[:, 8].astype(np.int64) & 3  # the touch code: 4 step + bond state
        b = inside & (state == 1)
        line = f"{path}: contacts {int(inside.sum())}, bonded {int(b.sum())}, broken {int((inside & (state == 2)).sum())}"
        if b.any():
            line += (f"; delta_max/D_eq median {np.median(eps[b]):.4f}, mean {eps[b].mean():.4f}, "
                     f"p90 {np.percentile(eps[b], 90):.4f}; summed delta_max {d[b, 7].sum():.5g} m")
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
