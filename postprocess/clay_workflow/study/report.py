"""Markdown report of a tillage study: one summary table, the paper's figures, and
for each of the paper's five findings whether this model reproduces it, judged
against the run-to-run spread of the same case in bins of another seed (the
runner's spread cases): a difference smaller than that spread is "not
significant". Disagreement is reported as disagreement; nothing is tuned per
case."""
import collections
import glob
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .experiments import report_lines
from .findings import findings, fmt, mm, repo_relative, seed_groups, seed_spread, spread_rule, spreads_of, study_cases
from .magnitudes import bed_lines, comparison_lines, magnitude_lines, magnitude_plot
from .report_plots import study_figures
from .restore import RECORD as RESTORED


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


def write_report(out_dir, res, scale, compare_with=None):
    """OUT/report.md from the finished cases res; compare_with: an earlier study's folder, set
    beside this one case by case and finding by finding (its report is not touched)."""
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
        for base, vals in sorted(seed_groups(res, relative=False).items()):
            if len(vals) >= 3:
                mean = sum(vals) / len(vals)
                sd = (sum((v - mean) ** 2 for v in vals) / (len(vals) - 1)) ** 0.5
                lines.append(f"- {base} in bins of {len(vals)} seeds: mean draft {fmt(mean)} N, standard deviation "
                             f"{fmt(sd)} N ({fmt(100 * sd / mean, '{:.1f}')} % of the mean)")
        sp = spreads_of(res)
        lines += ["", f"The spread is {spread_rule(res)}."]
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
    lines += [""] + report_lines(out_dir, judged, mass_scale_flag(res))
    lines += ["", f"![drafts]({os.path.basename(comparison_plot(out_dir, res))})", ""]
    lines += ["## Magnitudes", ""] + magnitude_lines(res, scale) + [""]
    before = study_cases(compare_with) if compare_with else None
    plot = magnitude_plot(out_dir, res, before)
    if plot:
        lines += [f"![drafts against McKyes-Ali]({plot})", ""]
    lines += ["## The bed", ""] + bed_lines(res) + [""]
    if compare_with:
        lines += ["## Before and after", ""] + comparison_lines(
            res, before, f"`{repo_relative(compare_with)}`", judged, findings(before, scale)) + [
            "", "Each study's findings are judged against its own seed spread.", ""]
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
