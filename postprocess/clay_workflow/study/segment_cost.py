"""What a pull segment's time went into, read off the segment's LIGGGHTS log.

The runner starts one LIGGGHTS process per segment with the same log.lammps, so each
segment's timing breakdown is lost unless it is read before the next segment starts: the
runner appends it to the case's segments.csv. The columns are LIGGGHTS' own end-of-run
statistics of the segment's longest run: the loop time, its Pair / Neigh / Comm / Output /
Modify / Other parts (s, averaged over the ranks by LIGGGHTS), the spheres and neighbour-list
pairs of the least and the most loaded rank, the neighbour-list pairs in all and the list
builds. Read beside the contacts per segment (postprocess/segment_cost.py counts them in the
segment's particle dump), they say whether a segment grows dearer through more neighbours,
more contacts or the ranks' imbalance.
"""
import csv
import os
import re

from ..io.cli import UserError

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
    blocks = run_blocks(open(log_path, errors="replace", encoding="utf-8").read())
    if not blocks:
        return None
    row = dict(max(blocks, key=lambda b: b["steps"]))
    row.update(segment=segment, wall_s=round(wall_s, 1))
    return row


def append_segment(folder, log_path, wall_s):
    """Appends the segment just run to folder/segments.csv (header on the first), numbered
    after the rows already there; nothing when the log has no run."""
    path = os.path.join(folder, "segments.csv")
    done = sum(1 for _ in open(path, encoding="utf-8")) - 1 if os.path.exists(path) else 0
    row = segment_row(log_path, done + 1, wall_s)
    if row is None:
        return None
    new = not os.path.exists(path)
    with open(path, "a", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, restval="")
        if new:
            w.writeheader()
        w.writerow({k: row.get(k, "") for k in COLUMNS})
    return row


def read_segments(folder):
    """The rows of a case's segments.csv as dicts of numbers (an empty list without it)."""
    path = os.path.join(folder, "segments.csv")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [{k: float(v) if v not in ("", None) else None for k, v in r.items()}
                for r in csv.DictReader(f)]


def contacts_in(radius, pos, moved):
    """Contacts per sphere (overlap > 0) over all spheres and over the 'moved' ones (a boolean
    mask: the bed the tool has set moving), and how many moved."""
    from ..lab.packing import coordination
    n_moved = int(moved.sum())
    mean_all, mean_moved = coordination(radius, pos, moved if n_moved else None)
    return mean_all, (mean_moved if n_moved else None), n_moved


def segment_table(folder, moved_m=0.005):
    """One row per segment: its statistics (segments.csv) and, from the last particle dump
    written within it when there is one (particles_<step>.vtk), the contacts per sphere over the bed
    and over the spheres moved more than moved_m since the pull began (the pressed bed ahead of
    the tool and its wake), and how many those are."""
    from ..io.vtk_io import dump_files, read_particles
    start = {line.split()[1]: float(line.split()[3])
             for line in open(os.path.join(folder, "pull_start.liggghts"), encoding="utf-8")}
    step0 = int(start["pullStartStep"])
    dumps = {int(re.findall(r"(\d+)\.vtk$", f)[0]) - step0: f for f in dump_files(folder, "particles")}
    rows, steps = [], 0
    for seg in read_segments(folder):
        before, steps = steps, steps + int(seg["steps"])
        row = dict(seg, pull_steps=steps)
        # the dumps fall every so many steps of the engine's count, not at the segments' ends:
        # the segment's last one stands for it
        inside = [k for k in dumps if before < k <= steps]
        if inside:
            row["dump_pull_step"] = max(inside)
            points, arrays = read_particles(dumps[max(inside)])
            missing = [k for k in ("radius", "dsp") if k not in arrays]
            if missing:  # the pull deck writes both (its 'dump parts')
                raise UserError(f"{TOOL}: {dumps[max(inside)]}: has no {' or '.join(missing)} "
                                "(a particle dump of input/tillage/pull.liggghts)")
            mean_all, mean_moved, n_moved = contacts_in(arrays["radius"], points, arrays["dsp"] > moved_m)
            row.update(contacts_per_sphere=mean_all, moved=n_moved,
                       contacts_per_moved_sphere=mean_moved)
        rows.append(row)
    return rows


TOOL = "segment_cost"
TABLE = (("segment", "segment", "{:.0f}"), ("pull_steps", "steps so far", "{:.0f}"),
         ("wall_s", "wall s", "{:.1f}"), ("pair_s", "pair s", "{:.1f}"), ("neigh_s", "neigh s", "{:.1f}"),
         ("comm_s", "comm s", "{:.1f}"), ("modify_s", "modify s", "{:.1f}"), ("other_s", "other s", "{:.1f}"),
         ("nlocal_min", "spheres, least loaded rank", "{:.0f}"),
         ("nlocal_max", "spheres, most loaded rank", "{:.0f}"),
         ("neighbors", "list pairs", "{:.0f}"), ("list_builds", "list builds", "{:.0f}"),
         ("contacts_per_sphere", "contacts per sphere", "{:.3f}"),
         ("moved", "spheres moved", "{:.0f}"),
         ("contacts_per_moved_sphere", "contacts per moved sphere", "{:.3f}"))


def markdown(rows):
    head = "| " + " | ".join(t for _, t, _ in TABLE) + " |\n|" + "---|" * len(TABLE) + "\n"
    return head + "".join(
        "| " + " | ".join(fmt.format(r[k]) if r.get(k) is not None else "" for k, _, fmt in TABLE) + " |\n"
        for r in rows)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seg = [r["segment"] for r in rows]
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for key, label in (("wall_s", "wall"), ("pair_s", "pair"), ("other_s", "other"), ("comm_s", "comm")):
        a.plot(seg, [r.get(key) for r in rows], "o-", label=label)
    a.set_ylabel("time per segment, s")
    a.legend()
    a.grid(alpha=0.3)
    first = rows[0]["neighbors"] or 1
    b.plot(seg, [r["neighbors"] / first for r in rows], "o-", label="list pairs / first segment's")
    with_c = [r for r in rows if r.get("contacts_per_moved_sphere") is not None]
    if with_c:
        c0 = with_c[0]["contacts_per_sphere"]
        b.plot([r["segment"] for r in with_c], [r["contacts_per_sphere"] / c0 for r in with_c], "s-",
               label="contacts per sphere / first dump's")
        m0 = with_c[0]["moved"] or 1
        b.plot([r["segment"] for r in with_c], [r["moved"] / m0 for r in with_c], "^-",
               label="spheres moved / first dump's")
    b.set_xlabel("segment")
    b.set_ylabel("relative to the first")
    b.legend()
    b.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    from ..io.cli import run_main
    return run_main(TOOL, _main, argv)


def _main(argv):
    from ..io.cli import Parser, check_png, refuse
    ap = Parser(prog=TOOL, description="What each segment of a pull cost, and why: the runner's "
                "segments.csv beside the contacts counted in the particle dumps.")
    ap.add_argument("case", help="a case folder of the runner (OUT/cases/NAME) with segments.csv")
    ap.add_argument("--moved-mm", type=float, default=5.0,
                    help="a sphere moved more than this since the pull began counts as moved, mm "
                         "(default 5)")
    ap.add_argument("--png", help="a plot of the segments' times and counts")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.case):
        refuse(TOOL, "CASE", a.case, "no such folder")
    for need in ("segments.csv", "pull_start.liggghts"):
        if not os.path.exists(os.path.join(a.case, need)):
            refuse(TOOL, "CASE", a.case, f"has no {need} (a case folder of postprocess/tillage_runner.py)")
    if not a.moved_mm > 0:
        refuse(TOOL, "--moved-mm", a.moved_mm, "must be > 0 mm")
    if a.png:
        check_png(TOOL, "--png", a.png)
    rows = segment_table(a.case, a.moved_mm / 1000)
    if not rows:
        refuse(TOOL, "CASE", a.case, "segments.csv has no segment")
    print(markdown(rows), end="")
    if a.png:
        plot(rows, a.png)
    return 0
