"""What a pull segment's time went into, read off the segment's LIGGGHTS log.

The runner starts one LIGGGHTS process per segment with the same log.lammps, so each
segment's timing breakdown is lost unless it is read before the next segment starts: the
runner appends it to the case's segments.csv. The columns are LIGGGHTS' own end-of-run
statistics of the segment's longest run: the loop time, its Pair / Neigh / Comm / Output /
Modify / Other parts (s, averaged over the ranks by LIGGGHTS), the spheres and neighbour-list
pairs of the least and the most loaded rank, the neighbour-list pairs in all and the list
builds. Read beside the contacts per segment (bench/segment_cost.py counts them in the
segment's particle dump), they say whether a segment grows dearer through more neighbours,
more contacts or the ranks' imbalance.
"""
import csv
import os
import re

COLUMNS = ("segment", "steps", "wall_s", "loop_s", "pair_s", "neigh_s", "comm_s", "output_s",
           "modify_s", "other_s", "atoms", "nlocal_min", "nlocal_max", "neighs_min", "neighs_max",
           "neighbors", "list_builds")
# LIGGGHTS 3.8 prints "Pair  time (%) = 12.3 (45.6)"; the part's name to the column's
PARTS = {"Pair": "pair_s", "Neigh": "neigh_s", "Comm": "comm_s", "Outpt": "output_s",
         "Modfy": "modify_s", "Other": "other_s"}


def run_blocks(text):
    """Every run's statistics in a LIGGGHTS log, in order: a dict of COLUMNS' keys (those the
    log gives) per 'Loop time' line."""
    blocks = []
    for chunk in re.split(r"^(?=Loop time of )", text, flags=re.M)[1:]:
        m = re.match(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", chunk)
        if not m:
            continue
        b = {"loop_s": float(m.group(1)), "steps": int(m.group(3)), "atoms": int(m.group(4))}
        for part, key in PARTS.items():
            p = re.search(rf"^{part}\s+time \(%\) = (\S+)", chunk, re.M)
            if p:
                b[key] = float(p.group(1))
        for what, lo, hi in (("Nlocal", "nlocal_min", "nlocal_max"),
                             ("Neighs", "neighs_min", "neighs_max")):
            p = re.search(rf"^{what}:\s+\S+ ave (\S+) max (\S+) min", chunk, re.M)
            if p:
                b[hi], b[lo] = int(float(p.group(1))), int(float(p.group(2)))
        for pattern, key in ((r"^Total # of neighbors = (\d+)", "neighbors"),
                             (r"^Neighbor list builds = (\d+)", "list_builds")):
            p = re.search(pattern, chunk, re.M)
            if p:
                b[key] = int(p.group(1))
        blocks.append(b)
    return blocks


def segment_row(log_path, segment, wall_s):
    """The row of segments.csv for one segment: its longest run's statistics (the segment's
    pull; the short runs around it set up and close), or None when the log has none (a
    segment that failed before its first step)."""
    if not os.path.exists(log_path):
        return None
    blocks = run_blocks(open(log_path, errors="replace").read())
    if not blocks:
        return None
    row = dict(max(blocks, key=lambda b: b["steps"]))
    row.update(segment=segment, wall_s=round(wall_s, 1))
    return row


def append_segment(folder, log_path, wall_s):
    """Appends the segment just run to folder/segments.csv (header on the first), numbered
    after the rows already there; nothing when the log has no run."""
    path = os.path.join(folder, "segments.csv")
    done = sum(1 for _ in open(path)) - 1 if os.path.exists(path) else 0
    row = segment_row(log_path, done + 1, wall_s)
    if row is None:
        return None
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, restval="")
        if new:
            w.writeheader()
        w.writerow({k: row.get(k, "") for k in COLUMNS})
    return row
