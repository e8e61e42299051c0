"""The study's numbers and verdicts: the finished cases of an output folder, the run-to-run
spread of the spread cases, and the paper's five findings judged against it. Read by the
report and the targeted experiments; imports neither."""
import collections
import glob
import json
import math
import os

from .restore import is_restored, source_of


def mm(summary, key):
    """A summary's length in mm (None when it is not there)."""
    v = summary.get(key)
    return 1000 * v if isinstance(v, (int, float)) else None


def fmt(v, f="{:.3g}"):
    return f.format(v) if isinstance(v, (int, float)) and math.isfinite(v) else "n/a"


def repo_relative(path):
    """A path inside a git checkout relative to the checkout's root, the nearest folder above it
    that holds a .git (a committed report names no machine's folders; a study run from a
    snapshot clone publishes into another checkout than its own); as given outside any."""
    here = os.path.abspath(path)
    while True:
        if os.path.exists(os.path.join(here, ".git")):
            return os.path.relpath(os.path.abspath(path), here)
        if os.path.dirname(here) == here:
            return path
        here = os.path.dirname(here)


def finished_cases(out_dir):
    """{case: summary} of every case in OUT/cases that finished (its 'done' marker)."""
    res = {}
    for path in sorted(glob.glob(os.path.join(out_dir, "cases", "*", "summary.json"))):
        folder = os.path.dirname(path)
        if os.path.exists(os.path.join(folder, "done")):
            res[os.path.basename(folder)] = json.load(open(path, encoding="utf-8"))
            if is_restored(folder):  # its metrics are those it was published with
                res[os.path.basename(folder)]["restored_from"] = source_of(folder)
    return res


def study_cases(folder):
    """{case: summary} of every case of a study's folder that has a draft, a published one too
    (published folders keep no 'done' markers): the earlier study a report compares with."""
    res = {}
    for path in sorted(glob.glob(os.path.join(folder, "cases", "*", "summary.json"))):
        s = json.load(open(path, encoding="utf-8"))
        if isinstance(s.get("draft_mean_N"), (int, float)):
            res[os.path.basename(os.path.dirname(path))] = s
    return res


# a far field (the median displacement of the spheres beyond 2.5 tool widths) of more than this
# share of the path's means the tool moved the bed as a whole (docs/tillage.md, metrics)
PLATE = 0.20


def plate_share(summary):
    """The far field over the path's of a case whose bed moved as a plate (more than PLATE of
    it), else None."""
    far, path = summary.get("background_displacement_m"), summary.get("path_displacement_m")
    if isinstance(far, (int, float)) and isinstance(path, (int, float)) and path > 0 and far / path > PLATE:
        return far / path
    return None


CULTIVATOR = ("cultivator-soft-wet", "cultivator-friable", "cultivator-hard-dry")


def cultivator_steps_kn(res, scale):
    """The cultivator's two steps between the soil states, kN, scaled to the paper's bin by
    1/scale^2 (a draft at bin and tool scale s is s^2 times the full bin's: forces scale with the
    areas that carry them), or None when a case is missing."""
    d = [res.get(n, {}).get("draft_mean_N") for n in CULTIVATOR]
    if not all(isinstance(x, (int, float)) and math.isfinite(x) for x in d):
        return None
    return [(d[1] - d[0]) / scale ** 2 / 1000, (d[2] - d[1]) / scale ** 2 / 1000]


def relative_difference(a, b):
    """(b - a) over their mean, -: symmetric, so a spread and a difference compare alike."""
    return (b - a) / (0.5 * (a + b))


def difference_text(a, b):
    """relative_difference(a, b) as the report writes it, with the ratio beside it: a difference
    over the mean reads as the plain one only while it is small (+95 % of the mean is 2.8 times)."""
    return f"{fmt(100 * relative_difference(a, b), '{:+.0f}')} % of their mean, ×{fmt(b / a, '{:.2f}')}"


def seed_groups(res, key="draft_mean_N", relative=True):
    """{TOOL-SOIL: [value in the bin of each seed]} of every case run in bins of more than one
    seed (TOOL-SOIL and TOOL-SOIL-seedN), finite values only; relative: each over its group's
    mean."""
    groups = {}
    for n in res:
        if "-seed" in n:
            base = n.split("-seed")[0]
            if base in res:
                groups.setdefault(base, [res[base].get(key)]).append(res[n].get(key))
    out = {}
    for base, vals in groups.items():
        vals = [v for v in vals if isinstance(v, (int, float)) and math.isfinite(v)]
        if len(vals) >= 2:
            mean = sum(vals) / len(vals)
            out[base] = [v / mean for v in vals] if relative else vals
    return out


# with three seeds or more the spread is a standard deviation: a difference between two single
# pulls is significant beyond 2 sqrt(2) times a pull's pooled standard deviation (two standard
# deviations of the difference of two pulls, about 95 % of it)
SPREAD_SD_FACTOR = 2 * math.sqrt(2)


def spread_rule(res):
    """How the seed spread is taken, in words: from the largest difference between two seeds, or
    from the pooled standard deviation where a case ran in bins of three seeds or more."""
    groups = seed_groups(res)
    many = {b: len(v) for b, v in groups.items() if len(v) >= 3}
    if many:
        return (f"{SPREAD_SD_FACTOR:.2f} (2√2) times the pooled standard deviation of a pull over the bins' "
                f"seeds ({', '.join(f'{b}: {n} seeds' for b, n in sorted(many.items()))}): two standard "
                "deviations of the difference between two pulls")
    return "the largest difference between the same case's pulls in bins of two seeds"


def seed_spread(res, key="draft_mean_N", relative=True):
    """The spread a difference of `key` between two cases is judged against, relative (for
    drafts) or absolute (for CVs), and the pairs (TOOL-SOIL, TOOL-SOIL-seedN, their
    difference) it is read from; (None, []) when no case was run twice. Where a case ran in bins
    of three seeds or more, SPREAD_SD_FACTOR times the pooled standard deviation over those
    cases (relative: of each value over its case's mean); else the largest difference between
    two seeds (over their mean). A value that is not a finite number (a specific draft without
    a disturbed area) counts in neither."""
    pairs = []
    for n in res:
        if "-seed" in n:
            base = n.split("-seed")[0]
            if base in res:
                a, b = res[base].get(key), res[n].get(key)
                if all(isinstance(v, (int, float)) and math.isfinite(v) for v in (a, b)):
                    pairs.append((base, n, abs(relative_difference(a, b)) if relative else abs(b - a)))
    if not pairs:
        return None, []
    many = [v for v in seed_groups(res, key, relative).values() if len(v) >= 3]
    if many:
        squares = sum(sum((x - sum(v) / len(v)) ** 2 for x in v) for v in many)
        dof = sum(len(v) - 1 for v in many)
        return SPREAD_SD_FACTOR * math.sqrt(squares / dof), pairs
    return max(p[2] for p in pairs), pairs


def seed_suffixes(res):
    """The spread seeds' case-name suffixes in res ('-seed1', ...), in order."""
    return sorted({"-seed" + n.split("-seed")[1] for n in res if "-seed" in n},
                  key=lambda x: (len(x), x))


# the seed spreads the findings are judged against (None where no case ran twice): of the mean
# draft (relative), of the specific draft (relative: the disturbed area has its own noise
# beside the draft's) and of the fluctuation about the trend (absolute)
Spreads = collections.namedtuple("Spreads", "draft specific fluctuation")


def spreads_of(res):
    return Spreads(seed_spread(res)[0], seed_spread(res, "specific_draft_kPa")[0],
                   seed_spread(res, "draft_cv_detrended", relative=False)[0])


def judge(diff, spread, expected):
    """A finding about a difference `diff`, against the seed spread: 'expected' is a function
    of diff that says whether its sign and size are what the paper found. A difference
    within the spread is not significant; without a spread it is judged as it stands."""
    if spread is not None and abs(diff) <= spread:
        return "**not significant**"
    return "**reproduced**" if expected(diff) else "**not reproduced**"


def combined(verdicts):
    """One verdict for a finding made of several differences: not reproduced if any is, else
    not significant if any is, else reproduced."""
    for v in ("**not reproduced**", "**not significant**"):
        if v in verdicts:
            return v
    return "**reproduced**"


def findings(res, scale, spreads=None):
    """The paper's five findings: (finding, verdict, the numbers). spreads: a Spreads to judge
    against, when they are not those of res's own seed cases (a targeted experiment's variant
    is judged against its baseline's)."""
    g = lambda name, key: res.get(name, {}).get(key)  # noqa: E731
    have = lambda *v: all(x is not None and math.isfinite(x) for x in v)  # noqa: E731
    spreads = spreads if spreads else spreads_of(res)
    spread, specific_spread, fluct_spread = spreads.draft, spreads.specific, spreads.fluctuation
    sp = f"seed spread {fmt(100 * spread, '{:.0f}')} %" if spread is not None else "no seed spread measured"
    ssp = (f"its seed spread {fmt(100 * specific_spread, '{:.0f}')} %" if specific_spread is not None
           else "no seed spread measured")
    def case_note(*cases):
        """'; not calibrated: ...' for the cases whose soil fragment is not a calibrated one, and
        '; bed moved as a plate: ...' for those whose far field is a sizeable part of the path's."""
        off = [f"{c} ({res[c].get('soil_calibration', 'not recorded')})" for c in cases
               if c in res and res[c].get("soil_calibration") != "calibrated"]
        plates = [f"{c} (far field {100 * plate_share(res[c]):.0f} % of the path)" for c in cases
                  if c in res and plate_share(res[c]) is not None]
        return (f"; not calibrated: {', '.join(off)}" if off else "") + \
            (f"; bed moved as a plate: {', '.join(plates)}" if plates else "")
    out = []
    # 1. cultivator: soft-wet < friable < hard-dry, about 0.25 kN per step (paper, 1:3 tools)
    d = [g(f"cultivator-{s}", "draft_mean_N") for s in ("soft-wet", "friable", "hard-dry")]
    f1 = "Cultivator draft rises from soft-wet to friable to hard-dry, by about 0.25 kN per step"
    if have(*d):
        steps = [relative_difference(d[0], d[1]), relative_difference(d[1], d[2])]
        v = combined([judge(x, spread, lambda x: x > 0) for x in steps])
        kn = cultivator_steps_kn(res, scale)
        out.append((f1, v, f"drafts {fmt(d[0])}, {fmt(d[1])}, {fmt(d[2])} N; steps {difference_text(d[0], d[1])}, "
                    f"and {difference_text(d[1], d[2])} ({sp}); scaled to the paper's bin by 1/s^2: "
                    f"{fmt(kn[0])} and {fmt(kn[1])} kN"
                    + case_note(*(f"cultivator-{s}" for s in ("soft-wet", "friable", "hard-dry")))))
    else:
        out.append((f1, "not run", ""))
    # 2. larger fluctuation in hard-dry soil: the standard deviation about the draft's trend over
    # the mean (tillage.draft_trend), not the CV, which a draft climbing through the window inflates
    fl = [g(f"cultivator-{s}", "draft_cv_detrended") for s in ("soft-wet", "hard-dry")]
    cv = [g(f"cultivator-{s}", "draft_cv") for s in ("soft-wet", "hard-dry")]
    dr = [g(f"cultivator-{s}", "draft_drift") for s in ("soft-wet", "hard-dry")]
    f2 = "Larger force fluctuation in hard-dry soil"
    if have(*fl):
        out.append((f2, judge(fl[1] - fl[0], fluct_spread, lambda x: x > 0),
                    f"fluctuation about the draft's trend (sd over the mean): soft-wet {fmt(fl[0])}, hard-dry "
                    f"{fmt(fl[1])} (seed spread: {fmt(fluct_spread) if fluct_spread is not None else 'not measured'}); "
                    f"the CV about the mean {fmt(cv[0])} and {fmt(cv[1])}, the trend's drift across the window "
                    f"{fmt(100 * dr[0], '{:+.0f}')} and {fmt(100 * dr[1], '{:+.0f}')} %"
                    + case_note("cultivator-soft-wet", "cultivator-hard-dry")))
    elif have(*cv):
        out.append((f2, "not judged", "the summaries have no fluctuation about the trend (written before "
                    "2026-12-17): recompute them (tillage_runner.py on OUT again)"))
    else:
        out.append((f2, "not run", ""))
    # 3. chisel and knife close, knife slightly higher: in every bin both tools were pulled
    # through (the first seed's and each spread seed's), one verdict over the pairs (combined)
    c = g("chisel-hard-dry", "draft_mean_N")
    f3 = "Chisel and knife subsoilers need close drafts, the knife slightly more"
    pairs3 = [(sfx, g(f"chisel-hard-dry{sfx}", "draft_mean_N"), g(f"knife-hard-dry{sfx}", "draft_mean_N"))
              for sfx in [""] + seed_suffixes(res)]
    pairs3 = [(sfx, a, b) for sfx, a, b in pairs3 if have(a, b)]
    if pairs3 and pairs3[0][0] == "":
        v = combined([judge(relative_difference(a, b), spread, lambda x: 0 < x <= 0.25) for _, a, b in pairs3])
        parts = [(f"in the bin of seed {sfx[len('-seed'):]}: " if sfx else "")
                 + f"chisel {fmt(a)} N, knife {fmt(b)} N ({difference_text(a, b)})" for sfx, a, b in pairs3]
        out.append((f3, v, "; ".join(parts) + f"; {sp}"
                    + case_note(*[f"{t}-hard-dry{sfx}" for sfx, _, _ in pairs3 for t in ("chisel", "knife")])))
    else:
        out.append((f3, "not run", ""))
    # 4. combined: higher draft, lower specific draft
    cb, cbs = g("combined-hard-dry", "draft_mean_N"), g("combined-hard-dry", "specific_draft_kPa")
    cs = g("chisel-hard-dry", "specific_draft_kPa")
    f4 = "The combined subsoiler needs more draft but less specific draft than the chisel"
    if have(cb, c, cbs, cs):
        x, y = relative_difference(c, cb), relative_difference(cs, cbs)
        v = combined([judge(x, spread, lambda x: x > 0), judge(y, specific_spread, lambda y: y < 0)])
        out.append((f4, v, f"draft {fmt(cb)} vs {fmt(c)} N ({difference_text(c, cb)}; {sp}); specific draft "
                    f"{fmt(cbs)} vs {fmt(cs)} kPa ({difference_text(cs, cbs)}; {ssp})"
                    + case_note("combined-hard-dry", "chisel-hard-dry")))
    else:
        out.append((f4, "not run", ""))
    # 5. hardpan about the same as fully hard soil: a finding of no difference
    hp, hd = g("combined-hardpan", "draft_mean_N"), g("combined-hard-dry", "draft_mean_N")
    f5 = "About the same draft in the hardpan profile as in fully hard soil"
    if have(hp, hd):
        x = relative_difference(hd, hp)
        limit = spread if spread is not None else 0.2
        v = "**reproduced**" if abs(x) <= limit else "**not reproduced**"
        # the criterion, said as one: 'about the same' is a difference within the seed spread
        within = "the " + sp if spread is not None else "20 % (no seed spread measured)"
        out.append((f5, v, f"hardpan {fmt(hp)} N, hard-dry {fmt(hd)} N ({difference_text(hd, hp)}); "
                    f"'about the same' read as a difference within {within}"
                    + case_note("combined-hardpan", "combined-hard-dry")))
    else:
        out.append((f5, "not run", ""))
    return out
