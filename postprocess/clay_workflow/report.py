"""Markdown report of a tillage study: one summary table, the paper's figures, and
for each of the paper's five findings whether this model reproduces it, judged
against the run-to-run spread of the same case in bins of another seed (the
runner's spread cases): a difference smaller than that spread is "not
significant". Disagreement is reported as disagreement; nothing is tuned per
case."""
import collections
import glob
import json
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .report_plots import study_figures
from .restore import RECORD as RESTORED, is_restored, source_of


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
            res[os.path.basename(folder)] = json.load(open(path))
            if is_restored(folder):  # its metrics are those it was published with
                res[os.path.basename(folder)]["restored_from"] = source_of(folder)
    return res


def relative_difference(a, b):
    """(b - a) over their mean, -: symmetric, so a spread and a difference compare alike."""
    return (b - a) / (0.5 * (a + b))


def difference_text(a, b):
    """relative_difference(a, b) as the report writes it, with the ratio beside it: a difference
    over the mean reads as the plain one only while it is small (+95 % of the mean is 2.8 times)."""
    return f"{fmt(100 * relative_difference(a, b), '{:+.0f}')} % of their mean, ×{fmt(b / a, '{:.2f}')}"


def seed_spread(res, key="draft_mean_N", relative=True):
    """The largest difference of `key` between a case and the same case in a bin of another
    seed (TOOL-SOIL and TOOL-SOIL-seedN), relative (for drafts) or absolute (for CVs), and
    the pairs it was taken from; (None, []) when no case was run twice. A pair whose value
    is not a finite number (a specific draft without a disturbed area) gives no spread."""
    pairs = []
    for n in res:
        if "-seed" in n:
            base = n.split("-seed")[0]
            if base in res:
                a, b = res[base].get(key), res[n].get(key)
                if all(isinstance(v, (int, float)) and math.isfinite(v) for v in (a, b)):
                    pairs.append((base, n, abs(relative_difference(a, b)) if relative else abs(b - a)))
    return (max(p[2] for p in pairs), pairs) if pairs else (None, [])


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
    def soil_note(*cases):
        """'; not calibrated: ...' for the cases whose soil fragment is not a calibrated one."""
        off = [f"{c} ({res[c].get('soil_calibration', 'not recorded')})" for c in cases
               if c in res and res[c].get("soil_calibration") != "calibrated"]
        return f"; not calibrated: {', '.join(off)}" if off else ""
    out = []
    # 1. cultivator: soft-wet < friable < hard-dry, about 0.25 kN per step (paper, 1:3 tools)
    d = [g(f"cultivator-{s}", "draft_mean_N") for s in ("soft-wet", "friable", "hard-dry")]
    f1 = "Cultivator draft rises from soft-wet to friable to hard-dry, by about 0.25 kN per step"
    if have(*d):
        steps = [relative_difference(d[0], d[1]), relative_difference(d[1], d[2])]
        v = combined([judge(x, spread, lambda x: x > 0) for x in steps])
        kn = [(d[1] - d[0]) / scale ** 2 / 1000, (d[2] - d[1]) / scale ** 2 / 1000]
        out.append((f1, v, f"drafts {fmt(d[0])}, {fmt(d[1])}, {fmt(d[2])} N; steps {difference_text(d[0], d[1])}, "
                    f"and {difference_text(d[1], d[2])} ({sp}); scaled to the paper's bin by 1/s^2: "
                    f"{fmt(kn[0])} and {fmt(kn[1])} kN"
                    + soil_note(*(f"cultivator-{s}" for s in ("soft-wet", "friable", "hard-dry")))))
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
                    + soil_note("cultivator-soft-wet", "cultivator-hard-dry")))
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
        out.append((f3, v, "; ".join(parts) + f"; {sp}"))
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
                    f"{fmt(cbs)} vs {fmt(cs)} kPa ({difference_text(cs, cbs)}; {ssp})"))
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
                    f"'about the same' read as a difference within {within}"))
    else:
        out.append((f5, "not run", ""))
    return out


def comparison_plot(out_dir, res):
    names = sorted(res)
    fig, ax = plt.subplots(figsize=(8, 4))
    x = range(len(names))
    ax.bar([i - 0.3 for i in x], [res[n]["draft_mean_N"] for n in names], 0.2,
           yerr=[res[n]["draft_std_N"] for n in names], label="DEM, mean ± sd (steady window)")
    ax.bar([i - 0.1 for i in x], [res[n]["analytical"]["mckyes_2d_N"] for n in names], 0.2, label="McKyes 2-D")
    ax.bar([i + 0.1 for i in x], [res[n]["analytical"]["mckyes_ali_N"] for n in names], 0.2,
           label="McKyes-Ali (side crescents)")
    ax.bar([i + 0.3 for i in x], [res[n]["analytical"]["asabe_d497_model_N"] for n in names], 0.2,
           label="ASABE D497 (scaled)")
    ax.set_xticks(list(x))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("draft (N)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out_dir, "drafts.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def count_of(n, noun):
    """'1 bin', '3 bins': a count with its noun (the report's totals)."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def wall_time_lines(res):
    """Per case the pull's wall time and ranks, per bin its build time, and the total."""
    lines = ["| case | pull wall h | ranks (processor grid) | bin build min |", "|---|---|---|---|"]
    total = 0.0
    bins = {}
    for n in sorted(res):
        s = res[n]
        w, b = s.get("wall_s"), s.get("bin_wall_s")
        total += w or 0.0
        if b is not None:
            bins[(s["soil"], s.get("seed"))] = b
        grids = " (" + ", ".join(s["processor_grids"]) + ")" if s.get("processor_grids") else ""
        lines.append(f"| {n} | {fmt(w / 3600, '{:.2f}') if w else 'n/a'} | {', '.join(map(str, s['ranks'])) if s.get('ranks') else 'n/a'}{grids} | "
                     f"{fmt(b / 60, '{:.1f}') if b else 'n/a'} |")
    total += sum(bins.values())
    lines += ["", f"Total: {total / 3600:.1f} h of wall time for {count_of(len(res), 'pull')} and "
              f"{count_of(len(bins), 'bin')} "
              "(each bin counted once)."]
    return lines


def mass_scales(res):
    """The density scaling factors of the cases, sorted (docs/tillage.md)."""
    return sorted({s.get("mass_scale") for s in res.values() if s.get("mass_scale") is not None})


def mass_scale_flag(res):
    """' --mass-scale F' when every case ran at one F other than 1, else ''."""
    factors = mass_scales(res)
    return f" --mass-scale {factors[0]:g}" if len(factors) == 1 and factors[0] != 1 else ""


def grid_flags(res):
    """The pull deck's processor grid of most cases as runner options (' --pull-var px=.. --pull-var
    py=..', '' on one rank or when not recorded), and the cases that ran on another grid."""
    counts = collections.Counter(g for s in res.values() for g in (s.get("processor_grids") or []))
    if not counts:
        return "", []
    grid = counts.most_common(1)[0][0]
    px, py, _ = grid.split("x")
    flags = "" if grid == "1x1x1" else f" --pull-var px={px} --pull-var py={py}"
    others = [f"{n} ({', '.join(s['processor_grids'])})" for n, s in sorted(res.items())
              if s.get("processor_grids") and s["processor_grids"] != [grid]]
    return flags, others


def rerun_lines(res, scale):
    """The commands that rerun one case, the matrix and its SLURM arrays with this study's
    scale, density scaling, ranks and processor grid, and the targeted experiments."""
    factors = mass_scales(res)
    ranks = sorted({r for s in res.values() for r in (s.get("ranks") or [])})
    f = mass_scale_flag(res)
    np_ = ranks[-1] if ranks else 1
    grid, others = grid_flags(res)
    base = (f"postprocess/tillage_runner.py --scale {scale:g} --travel 0.5{f} --np-per-case {np_} --jobs 1 "
            f"--dx-checkpoint 0.025{grid} --out OUT")
    scaling = ("density scaling F = " + ", ".join(f"{x:g}" for x in factors)
               + (": **the cases differ in F**" if len(factors) > 1 else " in every pull")) if factors else \
        "density scaling not recorded"
    return [f"This report's pulls: {scaling} (docs/tillage.md, density scaling). From a checkout, with the bins "
            "and cases in OUT (a killed case resumes from its last checkpoint, finished ones are skipped):", "",
            f"- one case: `{base} --cases chisel:hard-dry`",
            f"- the matrix (the paper's seven cases and the spread cases): `{base}`",
            f"- the same as SLURM job arrays (bins, pulls, report): `{base} --slurm` (`--dry-run` prints the scripts)",
            f"- the targeted experiments: `postprocess/tillage_runner.py --experiments all{f} --np-per-case 1 --out OUT`"] + \
        (["- the whole study at this scale, case by case, restoring what docs/results/full-scale holds and "
          "publishing it again after every case (what to run again after any interruption, also on a machine "
          "that starts anew): `scripts/fullscale-study.sh OUT`"] if scale == 1 else []) + \
        (["", "The processor grid (`--pull-var px=.. --pull-var py=..`, the pull deck's variables) only splits the "
          "work between the ranks; these cases ran on another one: " + "; ".join(others) + "."] if others else [])


def soil_lines(res):
    """Which soil fragments the cases ran with, and a warning for every one that is not a
    calibrated state's: the findings that involve it are about uncalibrated parameters."""
    used = sorted({(s.get("soil_fragment", "not recorded"), s.get("soil_calibration", "not recorded"))
                   for s in res.values()})
    lines = ["", "Soil (column 'soil'): *calibrated*, the state's fitted fragment (docs/calibration.md); "
             "*stand-in*, a state that could not be calibrated, run with its uncalibrated parameters; "
             "*uncalibrated*, clay-soil's starting parameters.", ""]
    lines += [f"- `{frag}`: {status}" for frag, status in used]
    off = [f for f, st in used if st != "calibrated"]
    if off:
        verb = "is" if len(off) == 1 else "are"
        lines += ["", f"**{len(off)} of the {len(used)} fragments {verb} not calibrated**: a finding that "
                  "involves their cases compares uncalibrated soil."]
    return lines


def write_report(out_dir, res, scale):
    spread, pairs = seed_spread(res)
    lines = [f"# Tillage study (bin scale {scale:g})", "",
             "Generated by `postprocess/tillage_runner.py` from every finished case in this folder. Forces "
             f"are on the model tools (1:3 implements, further scaled by {scale:g} with the bin). Steady "
             "window: 40-100 % of the travel (the paper's 200-500 mm of 500 mm). See docs/tillage.md.", "",
             "| case | soil | particles | draft mean N | draft sd N | CV | fluctuation | drift % | vertical N | "
             "lateral N | work J | "
             "disturbed area cm² | specific draft kPa | path mm | far field mm | McKyes 2-D N | McKyes-Ali N | "
             "ASABE D497 N |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for n in sorted(res):
        s = res[n]
        a = s["analytical"]
        lines.append(f"| {n} | {s.get('soil_calibration', 'not recorded')} | {s.get('particles') or 'n/a'} | "
                     f"{fmt(s['draft_mean_N'])} | {fmt(s['draft_std_N'])} | "
                     f"{fmt(s['draft_cv'])} | {fmt(s.get('draft_cv_detrended'))} | "
                     f"{fmt(100 * s['draft_drift'] if 'draft_drift' in s else None, '{:+.0f}')} | "
                     f"{fmt(s['vertical_mean_N'])} | {fmt(s['lateral_mean_N'])} | "
                     f"{fmt(s['work_J'])} | {fmt(s['disturbed_area_m2'] * 1e4)} | {fmt(s['specific_draft_kPa'])} | "
                     f"{fmt(mm(s, 'path_displacement_m'))} | {fmt(mm(s, 'background_displacement_m'))} | "
                     f"{fmt(a.get('mckyes_2d_N'))} | {fmt(a['mckyes_ali_N'])} | {fmt(a['asabe_d497_model_N'])} |")
    lines += ["", "CV: the draft's standard deviation over its mean in the steady window. Fluctuation: the standard "
              "deviation about the draft's straight-line trend there, over the mean, and drift: the trend's change "
              "across the window over the mean (a draft that climbs through the window has a large CV without "
              "fluctuating more; the fluctuation finding is judged on the fluctuation)."]
    lines += ["", "Path and far field: the median displacement over the steady window of the spheres in the tool's "
              "path, and of those more than 2.5 tool widths beside it (docs/tillage.md, metrics). The disturbed "
              "area counts each sphere's displacement less the bed's own motion, fitted to the far field (a "
              "translation, rotation and uniform strain), so a bed lifted or tilted as a plate is not counted "
              "as loosened. A far field that is a sizeable part of the path's still means the tool moved the "
              "bed as a whole: the bin's walls and floor carry part of that case's draft (docs/tillage.md, the "
              "bin's length; the bin-walls experiments below)."]
    lines += soil_lines(res)
    restored = sorted(n for n in res if res[n].get("restored_from"))
    experiments = len(glob.glob(os.path.join(out_dir, "experiments", "*", "cases", "*", RESTORED)))
    if restored or experiments:
        lines += ["", "Restored from a published folder (the runner's `--restore`: pulled before this folder's "
                  "machine started anew; their metrics are those they were published with, not recomputed here; "
                  "a bin built here again for a case still to pull is checked to be the one they were pulled "
                  "through): " + "; ".join(f"{n} (`{repo_relative(res[n]['restored_from'])}`)" for n in restored)
                  + (("; and " if restored else "") + f"{experiments} of the targeted experiments' cases"
                     if experiments else "") + "."]
    lines += ["", "## Run-to-run spread", ""]
    if pairs:
        lines += [f"- {b} against {n}: mean drafts {fmt(res[b]['draft_mean_N'])} and {fmt(res[n]['draft_mean_N'])} N, "
                  f"{fmt(100 * x, '{:.1f}')} % of their mean apart (CV {fmt(res[b]['draft_cv'])} and {fmt(res[n]['draft_cv'])}; "
                  f"fluctuation {fmt(res[b].get('draft_cv_detrended'))} and {fmt(res[n].get('draft_cv_detrended'))}; "
                  f"specific draft {fmt(res[b]['specific_draft_kPa'])} and {fmt(res[n]['specific_draft_kPa'])} kPa)"
                  for b, n, x in pairs]
        sp = spreads_of(res)
        lines += ["", f"A difference between cases smaller than {fmt(100 * spread, '{:.1f}')} % in draft, "
                  f"{fmt(100 * sp.specific, '{:.1f}') if sp.specific is not None else 'n/a'} % in specific draft "
                  f"or {fmt(sp.fluctuation) if sp.fluctuation is not None else 'n/a'} in fluctuation is not significant "
                  "(every difference here is over the two values' mean, so that a difference and a spread compare "
                  "alike; the findings give the ratio beside it)."]
    else:
        lines += ["No case was run in a bin of a second seed: the findings are judged without a spread."]
    lines += ["", "## The paper's findings", "", "| finding | this model | numbers |", "|---|---|---|"]
    judged = findings(res, scale)
    for f, v, num in judged:
        lines.append(f"| {f} | {v} | {num} |")
    from .experiments import report_lines
    lines += [""] + report_lines(out_dir, judged, mass_scale_flag(res))
    lines += ["", f"![drafts]({os.path.basename(comparison_plot(out_dir, res))})", ""]
    for title, name in study_figures(out_dir, res):
        lines += [f"### {title}", "", f"![{title}]({name})", ""]
    lines += ["## Wall time", ""] + wall_time_lines(res) + [""]
    lines += ["## Rerun", ""] + rerun_lines(res, scale) + [""]
    lines += ["## Cases", ""]
    for n in sorted(res):
        lines += [f"### {n}", "", f"![forces](cases/{n}/forces.png) ![loosening](cases/{n}/loosening.png)"]
        picture = os.path.join(out_dir, "cases", n, "paraview.png")
        if os.path.exists(picture):
            lines.append(f"![ParaView](cases/{n}/paraview.png)")
        lines.append("")
    path = os.path.join(out_dir, "report.md")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return path
