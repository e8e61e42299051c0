"""Progress and ETA of a study that runs over many sessions (tillage_runner.py --status): per
case its state (done, under way to the travel it has reached, not started), its wall time so
far, and an estimate of what is left; per bin whether it is built. Nothing runs.

The estimate: a case under way goes on at the mean rate of its segments so far (the cost of a
segment grew over the travel in the full-scale pulls, so this is a lower bound); a case not
started whose bin is built costs the finished cases' mean wall time per time step times its own
steps: the steps of a travel go as 1/dt, and dt differs fourfold between the soils (the pull's
dt by default is the bin's binDt times sqrt(F), input/tillage/pull.liggghts; the full-scale
soft-wet pull, dt 54 µs, took 0.41 h where the hard-dry ones at 13.4 µs took 1.7-2.1 h), so the
mean wall time of the finished cases would put a stiff soil's case at a soft one's cost. A case
not started whose bin is not built (its dt not known yet) costs the mean wall time of the
finished cases; with none finished, it is not estimated. A bin not built that a case still to
pull needs costs the mean build time of the built ones and of the bins the finished cases
record (summary.json's bin_wall_s: a machine that started anew restores the cases, not their
bins). All per unit of the bin's length factor (the -lenF of its folder's name: the spheres,
and so the cost of a step, grow with the bin's length), so that a long bin's case is not
estimated at a short one's cost.

The machine's speed varies between the sessions a study spans (bench/README.md: the same first
segment of the same bin took 399 s in one session and 935 s in another), and the finished cases
carry the speed of the sessions they ran in; the status compares the first segments (mostly the
tool's approach: the bed's cost) of the cases under way with the finished cases' and says by how
much the estimates of the cases not started may be off."""
import glob
import json
import math
import os
import statistics

from ..io.deck_io import read_bin_info, read_csv
from .matrix import bin_length_of


def wall_seconds(path):
    """The summed first column of a wall_s.txt / build_wall_s.txt (0 when absent)."""
    if not os.path.exists(path):
        return 0.0
    return sum(float(line.split()[0]) for line in open(path, encoding="utf-8") if line.strip())


def first_segment(folder):
    """The wall time of a case's first segment, s (the first line of its wall_s.txt), or None."""
    path = os.path.join(folder, "wall_s.txt")
    if not os.path.exists(path):
        return None
    lines = [line for line in open(path, encoding="utf-8") if line.strip()]
    return float(lines[0].split()[0]) if lines else None


def travelled(folder):
    """The travel a case has reached, m: the largest displacement in its CSV parts
    (forces_from<step>.csv; the parts of a segment cut short are removed on resume)."""
    best = 0.0
    for path in glob.glob(os.path.join(folder, "forces_from*.csv")):
        try:
            d = read_csv(path, "forces")
        except ValueError:  # a part with a header and no rows yet
            continue
        if d["displacement_m"]:
            best = max(best, max(d["displacement_m"]))
    return best


def summary_number(folder, key):
    """A positive number a finished case's summary.json records under key, or None: its dt_s
    and mass_scale, and the bin_wall_s of its bin (which a case restored from a published folder
    on a machine that started anew brings, though not the bin)."""
    path = os.path.join(folder, "summary.json")
    v = (json.load(open(path, encoding="utf-8")) if os.path.exists(path) else {}).get(key)
    return v if isinstance(v, (int, float)) and v > 0 else None


def pull_dt(folder):
    """A finished case's time step, s, and density scaling F; None for what it does not record."""
    return summary_number(folder, "dt_s"), summary_number(folder, "mass_scale")


def built_bin_dt(bin_folder, mass_scale):
    """The time step a pull through a built bin will take, s: the bin's binDt times sqrt(F)
    (input/tillage/pull.liggghts), or None when the bin is not built or F is not known."""
    if mass_scale is None or not os.path.exists(os.path.join(bin_folder, "soilbin.restart")):
        return None
    try:
        return read_bin_info(bin_folder)["binDt"] * math.sqrt(mass_scale)
    except (OSError, ValueError, KeyError):  # an info file of an older deck: no dt to go by
        return None


def case_state(folder, travel_m):
    """('done' | 'under way' | 'not started', travel reached m, wall s so far)."""
    wall = wall_seconds(os.path.join(folder, "wall_s.txt"))
    if os.path.exists(os.path.join(folder, "done")):
        return "done", travel_m, wall
    x = travelled(folder) if os.path.isdir(folder) else 0.0
    return ("under way" if x > 0 else "not started"), x, wall


def status_lines(runs, travel_m):
    """runs: [(label, case folder, bin folder)]. The table of the cases and bins, and the total
    estimate of what is left (h)."""
    states = [(label, case_state(folder, travel_m), b) for label, folder, b in runs]
    # wall times per unit length factor, and wall time times dt (per step, up to the travel's
    # length over the speed, the same for every case of a study)
    done = [(w / bin_length_of(b), *pull_dt(folder)) for (_, folder, b), (_, (st, _, w), _) in zip(runs, states)
            if st == "done" and w > 0]
    per_case = sum(w for w, _, _ in done) / len(done) if done else None
    timed = [w * dt for w, dt, _ in done if dt]
    per_case_dt = sum(timed) / len(timed) if timed else None
    # the study's F, as its finished cases ran it (one F for all, or none to go by)
    factors = {f for _, dt, f in done if dt}
    mass_scale = factors.pop() if len(factors) == 1 and None not in factors else None
    built = {b: wall_seconds(os.path.join(b, "build_wall_s.txt")) for _, _, b in runs
             if os.path.exists(os.path.join(b, "soilbin.restart"))}
    # build times per bin: those built here, and those the finished cases record for theirs
    builds = dict(built)
    for (_, folder, b), (_, (st, _, _), _) in zip(runs, states):
        if st == "done" and b not in builds and (w := summary_number(folder, "bin_wall_s")):
            builds[b] = w
    per_bin = sum(w / bin_length_of(b) for b, w in builds.items()) / len(builds) if builds else None
    lines = ["| case | state | travel mm | wall h | left h (estimate) |", "|---|---|---|---|---|"]
    left, unknown = 0.0, 0
    for label, (st, x, w), b in states:
        if st == "done":
            rest = 0.0
        elif st == "under way" and w > 0:
            rest = w / x * (travel_m - x)
        else:
            dt = built_bin_dt(b, mass_scale)
            if dt and per_case_dt is not None:
                rest = per_case_dt / dt * bin_length_of(b)
            else:
                rest = per_case * bin_length_of(b) if per_case is not None else None
        if rest is None:
            unknown += 1
        else:
            left += rest
        lines.append(f"| {label} | {st} | {1000 * x:.0f} of {1000 * travel_m:.0f} | {w / 3600:.2f} | "
                     f"{'n/a' if rest is None else f'{rest / 3600:.2f}'} |")
    # a bin is to build only for a case still to pull: the bin of cases all done (pulled here, or
    # restored from a published folder on a machine that lost the bin) is not built again
    missing_bins = sorted({b for _, (st, _, _), b in states if st != "done" and b not in built})
    if missing_bins:
        if per_bin is None:
            unknown += len(missing_bins)
        else:
            left += per_bin * sum(bin_length_of(b) for b in missing_bins)
    firsts = {"done": [], "under way": []}  # first segments' wall s per unit length factor
    for (_, folder, b), (_, (state, _, _), _) in zip(runs, states):
        first = first_segment(folder)
        if state in firsts and first:
            firsts[state].append(first / bin_length_of(b))
    speed = []
    if firsts["done"] and firsts["under way"]:
        now, then = statistics.median(firsts["under way"]), statistics.median(firsts["done"])
        speed = [f"Speed: the cases under way ran their first segment in {now:.0f} s, the finished ones in "
                 f"{then:.0f} s (medians per unit bin length): {now / then:.2f} times. The estimates of the cases "
                 "not started take the finished cases' wall times and may be off by about that factor."]
    lines += ["", f"Bins: {len(built)} built, {len(missing_bins)} to build"
              + (f" (about {per_bin / 60:.0f} min each at the paper's length, times a bin's length factor)" if missing_bins and per_bin else "") + ".",
              (f"Left: about {left / 3600:.1f} h of wall time, one run after another (--jobs N side by side "
               "divides it)" if left > 0 or not unknown else "Left: no estimate yet")
              + (f"; {unknown} {'case or bin' if unknown == 1 else 'cases or bins'} without an estimate "
                 "(nothing of their kind finished yet)" if unknown else "")
              + ". A case under way is estimated at its rate so far: a lower bound where the cost grows with travel"
              + ("; a case not started whose bin is built, at the finished cases' wall time per time step" if timed else "")
              + "."]
    return lines + speed
