"""Targeted experiments (docs/tillage.md, targeted experiments): for each of the paper's five
findings, the most likely reason this model might not reproduce it, and a run that changes
that one thing and nothing else.

An experiment runs its cases twice at EXPERIMENT_SCALE (about 4,200 spheres: minutes of one
core, against hours of two for a full-scale case): in the study's own preparation (the
baseline) and in a variant that differs in the one thing; it judges the finding in both
(report.findings) against the baseline's run-to-run spread (the baseline runs the study's
spread cases too, in a bin of the next seed).
The baseline and every variant are runner outputs of their own, OUT/experiments/<variant>/, so
that a case two experiments share runs once, and a killed run resumes like any other. Nothing
is tuned: a variant is the same for every case it runs.

  tillage_runner.py --experiments all --out OUT --mass-scale 9 --np-per-case 1
  tillage_runner.py --experiments bin-walls-chisel-knife --list
"""
import copy
import math
import os
from dataclasses import dataclass

from ..io.cli import refuse
from ..io.deck_io import fix_prefix, property_line, read_fragment
from ..io.paths import ROOT
from .findings import finished_cases, findings, fmt, mm, relative_difference, spreads_of
from .matrix import SPREAD
from .report_plots import study_figures

REPRODUCED, NOT_REPRODUCED, NOT_SIGNIFICANT = "**reproduced**", "**not reproduced**", "**not significant**"

# the bin and tool scale of every experiment: half the paper's size, the bin's radii (4-10 mm)
EXPERIMENT_SCALE = 0.5
# the long bin, in multiples of the paper's 650 mm: the calibrated hard-dry packing (shear box
# c 771 kPa, phi 63 deg) puts a Rankine passive wedge d / tan(45 - phi/2) = 4.2 d ahead of a
# tine d deep (docs/results/full-scale/README.md); at half scale, 0.38 m for the 90 mm tine.
# 2.5 x 0.325 m leaves 0.56 m between the tool and the rear wall at the end of the travel.
LONG_BIN = 2.5
# the pan's top in the two pan-depth variants, m below the surface at full scale (the
# hardpan fragment's: 0.15 m, 30 mm above the 180 mm tool's tip)
PAN_TOPS = (0.10, 0.20)
CALIBRATED = os.path.join(ROOT, "input", "soils", "calibrated")
UNCALIBRATED = os.path.join(ROOT, "input", "soils")


def brittle_lines(soil, path):
    """The fragment's clayBrittleBond set to 1 for every type pair, as the calibration
    overrides a parameter (deck_io.property_line)."""
    n = len(read_fragment(path)[1]["clayBrittleBond"])
    return property_line("clayBrittleBond", [[1] * n] * n, fix_prefix(path), "brittle")


def floor_anchored_lines(soil, path):
    """The pull deck's anchorFloor set to 1: the bed's bottom layer held in place, so that the
    bed above, bonded to it by its own law, cannot leave the floor as a plate
    (input/tillage/pull.liggghts)."""
    return "variable anchorFloor delete\nvariable anchorFloor equal 1\n"


def pan_top_lines(top):
    def lines(soil, path):
        return f"variable clayPanTop delete\nvariable clayPanTop equal {top:g}\n" if soil == "hardpan" else ""
    return lines


@dataclass(frozen=True)
class Variant:
    change: str                # what differs from the baseline (the report's words)
    bin_length: float = 1.0    # the bins' length factor (tillage_runner.py --bin-length)
    soils: str = CALIBRATED    # the fragments it starts from
    extra: object = None       # extra(soil, fragment path) -> lines appended to that soil's copy
    changes: tuple = None      # the soils it changes (None: all): a case of another soil is the baseline's
    pull_only: bool = False    # its extra lines are the pulls' only: it pulls through the baseline's bins
    # ((tool, mesh), ...): the tools it pulls with another mesh (meshes/tools.json), through the
    # baseline's bins; it runs those tools' cases only, the others are the baseline's
    tool_meshes: tuple = ()
    # the verdict the likely reason predicts under this change: reproduced, for a change that
    # removes the reason; not reproduced, for a control that moves the other way
    predicts: str = REPRODUCED


VARIANTS = {
    "baseline": Variant("the study's preparation: the calibrated fragments, the paper's bin length"),
    "long-bin": Variant(f"the bin {LONG_BIN:g} times as long (the rear wall 0.56 m ahead of the tool at the "
                        "end of the travel, half scale), nothing else", bin_length=LONG_BIN),
    "uncalibrated": Variant("clay-soil's uncalibrated fragments (input/soils/: Table 2's parameters) in place of "
                            "the calibrated ones", soils=UNCALIBRATED),
    # in the pull only: a soft-wet bed prepared with brittle bonds does not come to rest when it is
    # demoulded (its bonds break as it expands and it creeps on), so the two states could not be
    # prepared alike; pulled through the baseline's bins, only the bonds' failure under the tool
    # differs (docs/tillage.md, targeted experiments)
    "brittle": Variant("brittle bonds (clayBrittleBond 1 for every pair: a bond breaks for good when its "
                       "contact slides) in the pull, through the baseline's bins", extra=brittle_lines,
                       pull_only=True),
    # in the pull only: the bin is built as every bin is; from the pull's start its bottom layer
    # is held in place (docs/tillage.md, targeted experiments). Not a soil-typed floor: a wall of
    # the soil's modulus halves the contact's plastic stiffness, and the calibrated cohesion's
    # stiffness then exceeds it (the law refuses the pair; docs/contact-model.md)
    "floor-anchored": Variant("the bed's bottom layer held in place (the spheres resting on the floor fixed, "
                              "the bed bonded to them as to subsoil, so that it cannot leave the floor) in the "
                              "pull, through the baseline's bins", extra=floor_anchored_lines, pull_only=True),
    # the knife subsoiler at the chisel's widths (meshes/make_tools.py, knife-wide), its 45 deg
    # rake and 60 mm edge kept: the two tools then differ in the point's angle and length only
    "knife-wide": Variant("the knife as wide as the chisel (its point 20 mm and shank 10 mm across, against "
                          "8 and 8 mm; its 45° rake and 60 mm edge kept: meshes/make_tools.py, knife-wide), "
                          "through the baseline's bins", tool_meshes=(("knife", "knife-wide"),), pull_only=True),
}
for _top in PAN_TOPS:
    VARIANTS[f"pan-top-{_top:.2f}"] = Variant(
        f"the pan's top at {_top:g} m below the surface (full scale) in place of the hardpan fragment's 0.15 m",
        extra=pan_top_lines(_top), changes=("hardpan",),
        # deeper than the fragment's 0.15 m the pan meets less of the tine: the reason predicts a
        # hardpan draft further below the hard-dry one, the finding further from reproduced
        predicts=REPRODUCED if _top < 0.15 else NOT_REPRODUCED)


@dataclass(frozen=True)
class Experiment:
    name: str
    finding: int      # the finding it tests: 1-5, report.findings' order
    reason: str       # the likely reason it tests
    variants: tuple   # names in VARIANTS
    cases: tuple      # (tool, soil): the cases the finding compares


WALLS = ("the bin's walls and floor: the calibrated hard-dry packing's passive wedge is longer than the bin "
         "ahead of the tool, so the tool moves the whole bed (pushed toward the rear wall, and behind the tool "
         "lifted off the steel floor and tilted as a plate) and the draft is set by the bin as much as by the "
         "tool (docs/results/full-scale/README.md)")
EXPERIMENTS = (
    Experiment("soil-parameters", 1,
               "the calibration's fitted parameters order the three states' strengths otherwise than Table 2's "
               "(the cultivator works in the top 100 mm, within reach of no wall's wedge: the bin is not the "
               "likely reason)", ("uncalibrated",),
               (("cultivator", "soft-wet"), ("cultivator", "friable"), ("cultivator", "hard-dry"))),
    Experiment("brittle-bonds", 2,
               "ductile bonds: the paper's larger fluctuation in hard-dry soil comes from clods breaking off, "
               "which the law's bonds (plastic, never broken) do not do", ("brittle",),
               (("cultivator", "soft-wet"), ("cultivator", "hard-dry"))),
    Experiment("bin-walls-chisel-knife", 3, WALLS, ("long-bin", "floor-anchored"),
               (("chisel", "hard-dry"), ("knife", "hard-dry"))),
    Experiment("knife-width", 3,
               "the tools' widths: the paper puts its knife's slightly larger draft down to the cutting angle, and "
               "gives neither tool's width; the model's knife blade is 8 mm across against the chisel's 20 mm "
               "point (docs/tools.md), and its narrowness may outweigh its steeper rake (45° against 25°)",
               ("knife-wide",), (("chisel", "hard-dry"), ("knife", "hard-dry"))),
    Experiment("bin-walls-combined", 4, WALLS, ("long-bin", "floor-anchored"),
               (("chisel", "hard-dry"), ("combined", "hard-dry"))),
    Experiment("pan-depth", 5,
               "the pan's depth against the tool's: with its top at 0.15 m the pan meets only the lowest 30 mm "
               "of the 180 mm tine, and the paper finds that the draft falls when the tool works above the pan",
               tuple(f"pan-top-{t:.2f}" for t in PAN_TOPS), (("combined", "hardpan"), ("combined", "hard-dry"))),
)
BY_NAME = {e.name: e for e in EXPERIMENTS}


def select(spec):
    """The experiments of --experiments: 'all' or NAME[,NAME...]; an unknown name is an error."""
    if spec == "all":
        return list(EXPERIMENTS)
    names = spec.split(",")
    unknown = [n for n in names if n not in BY_NAME]
    if unknown:
        refuse("tillage_runner", "--experiments", spec,
               f"unknown experiment {', '.join(unknown)} (known: {', '.join(BY_NAME)}, or all)")
    return [BY_NAME[n] for n in names]


def variant_dir(out, variant):
    return os.path.join(out, "experiments", variant)


def variant_cases(variant, cases):
    """The cases a variant runs itself (the others are the baseline's)."""
    v = VARIANTS[variant]
    if v.tool_meshes:
        return [c for c in cases if c[0] in dict(v.tool_meshes)]
    return [c for c in cases if v.changes is None or c[1] in v.changes]


def plan(experiments, seed):
    """{variant: [(tool, soil, bin seed)]}: what the experiments run, the baseline first, each
    case once; the baseline also runs the study's spread cases in a bin of seed + 1."""
    runs = {"baseline": []}
    for e in experiments:
        for c in e.cases:
            if (*c, seed) not in runs["baseline"]:
                runs["baseline"].append((*c, seed))
        for v in e.variants:
            runs.setdefault(v, [])
            for c in variant_cases(v, e.cases):
                if (*c, seed) not in runs[v]:
                    runs[v].append((*c, seed))
    runs["baseline"] += [(t, s, seed + 1) for t, s in SPREAD]
    return runs


def write_soils(variant, folder, soils, write=True):
    """The variant's soil fragments: copies of its starting fragments, with its extra lines
    appended to each soil it changes; returns the folder to pass as --soils (write=False:
    only the folder)."""
    v = VARIANTS[variant]
    if v.extra is None:
        return v.soils
    if not write:
        return folder
    os.makedirs(folder, exist_ok=True)
    for soil in soils:
        src = os.path.join(v.soils, f"{soil}.liggghts")
        dest = os.path.join(folder, f"{soil}.liggghts")
        extra = v.extra(soil, src) if v.changes is None or soil in v.changes else ""
        text = open(src, encoding="utf-8").read() + (f"# targeted experiment '{variant}': {v.change}\n{extra}" if extra else "")
        # rewritten only when it changes: the bins record their fragment's hash and are reused
        if not os.path.exists(dest) or open(dest, encoding="utf-8").read() != text:
            with open(dest, "w", encoding="utf-8") as f:
                f.write(text)
    return folder


def variant_args(args, variant, cases, write=True):
    """The runner's options for one variant: its own OUT, the experiments' scale, its bin
    length and its soil fragments; everything else (travel, speed, density scaling, ranks)
    as the run's."""
    vargs = copy.copy(args)
    vargs.out = variant_dir(args.out, variant)
    vargs.study_out = args.out  # where OUT/STOP pauses it
    vargs.scale = EXPERIMENT_SCALE
    v = VARIANTS[variant]
    vargs.bin_length = v.bin_length
    vargs.soils = write_soils(variant, os.path.join(vargs.out, "soils"), sorted({s for _, s, _ in cases}), write)
    vargs.tool_meshes = dict(v.tool_meshes)
    if v.pull_only:
        # the baseline's bins, built (or checked) from the baseline's fragments
        vargs.bins_out = variant_dir(args.out, "baseline")
        vargs.bin_soils = VARIANTS["baseline"].soils
    return vargs


def planned_runs(args, experiments):
    """[(variant, its runner options, (tool, soil, seed))] of plan, without writing anything
    (for --list and --status)."""
    runs = []
    for variant, cases in plan(experiments, args.seed).items():
        vargs = variant_args(args, variant, cases, write=False)
        runs += [(variant, vargs, c) for c in cases]
    return runs


def run_experiments(args, experiments, run_tasks, jobs, restore=None):
    """Runs every variant's cases in one pool of `jobs` (run_tasks(tasks, jobs, bins_only): the
    runner's own loop): all the bins first (the brittle variant pulls through the baseline's),
    then all the pulls, the baseline's first. restore(tasks): the runner's --restore, first."""
    tasks = []
    for variant, cases in plan(experiments, args.seed).items():
        if cases:
            print(f"[experiment] {variant}: {VARIANTS[variant].change}: "
                  f"{', '.join(f'{t}:{s}:{seed}' for t, s, seed in cases)}", flush=True)
            vargs = variant_args(args, variant, cases)
            tasks += [(vargs, c) for c in cases]
    if restore:
        restore(tasks)
    return run_tasks(tasks, jobs, args.bins_only)


def outcome(baseline, variant, moved=True, predicts=REPRODUCED):
    """What a variant's verdict says against the baseline's, in words. moved: whether the change
    moved one of its cases beyond the seed spread (change_of); a verdict that flips while no
    case moved is the spread's doing. predicts: the verdict the reason predicts (Variant)."""
    if baseline == variant == REPRODUCED:
        return "the finding holds with and without the change: nothing to explain at this scale"
    if not moved:
        return ("the change moved none of its cases beyond the seed spread: the experiment cannot tell, "
                "at this scale")
    if baseline == variant == NOT_SIGNIFICANT:
        return "not significant with or without the change: the experiment cannot tell, at this scale"
    if variant == predicts != baseline:
        if variant == REPRODUCED:
            return f"with the change the finding is reproduced (baseline: {baseline}): the reason is supported"
        return f"the change moves the verdict from {baseline} to {variant}, as the reason predicts: it is supported"
    if baseline == variant:
        if variant == predicts:
            return (f"the verdict stays {variant}, as the reason predicts for this change: consistent with it, "
                    "not a test of it")
        return f"the change leaves the verdict as it is ({variant}): it is not the reason, at this scale"
    if variant in (REPRODUCED, NOT_REPRODUCED):
        return (f"the change moves the verdict from {baseline} to {variant}, against the reason's prediction "
                f"({predicts}): the reason is not supported")
    return f"the change moves the verdict from {baseline} to {variant}"


def change_of(base, own, cases, finding, spreads):
    """What the variant did to its own cases: [(case, quantity, baseline's, variant's,
    difference, seed spread, relative)], the quantity the finding compares (the fluctuation
    about the trend for finding 2, the draft and the specific draft for finding 4, the draft
    otherwise), the difference relative (over the pair's mean) for drafts, absolute for the
    fluctuation; spreads: a report.Spreads."""
    keys = ([("draft_cv_detrended", spreads.fluctuation, False)] if finding == 2
            else [("draft_mean_N", spreads.draft, True)])
    if finding == 4:
        keys.append(("specific_draft_kPa", spreads.specific, True))
    rows = []
    for n in cases:
        for key, spread, relative in keys:
            a, b = base.get(n, {}).get(key), own.get(n, {}).get(key)
            if all(isinstance(x, (int, float)) and math.isfinite(x) for x in (a, b)):
                rows.append((n, key, a, b, relative_difference(a, b) if relative else b - a, spread, relative))
    return rows


def moved(changes):
    """Whether a change moved a case beyond the seed spread (without a spread: at all)."""
    return any(abs(d) > (spread if spread is not None else 0.0) for *_, d, spread, _ in changes)


def change_text(changes):
    names = {"draft_cv_detrended": "fluctuation", "draft_mean_N": "draft", "specific_draft_kPa": "specific draft"}
    units = {"draft_cv_detrended": "", "draft_mean_N": " N", "specific_draft_kPa": " kPa"}
    def diff(d, spread, relative):
        if relative:
            return f"{fmt(100 * d, '{:+.0f}')} % of their mean against a seed spread of {fmt(100 * spread, '{:.0f}') if spread is not None else 'n/a'} %"
        return f"{fmt(d, '{:+.3f}')} against a seed spread of {fmt(spread) if spread is not None else 'n/a'}"
    return "; ".join(f"{n} {names[k]} {fmt(a)} → {fmt(b)}{units[k]} ({diff(d, spread, rel)})"
                     for n, k, a, b, d, spread, rel in changes)


def results(out):
    """Per experiment: its finding, reason, and per variant the half-scale verdicts and numbers
    of the baseline and the variant, or what is missing. Every case read is a finished one."""
    base = finished_cases(variant_dir(out, "baseline"))
    spreads = spreads_of(base)
    rows = []
    for e in EXPERIMENTS:
        names = [f"{t}-{s}" for t, s in e.cases]
        row = {"experiment": e, "variants": []}
        have_base = all(n in base for n in names)
        b = findings(base, EXPERIMENT_SCALE, spreads)[e.finding - 1] if have_base else None
        for v in e.variants:
            own = finished_cases(variant_dir(out, v))
            mine = {f"{t}-{s}" for t, s in variant_cases(v, e.cases)}
            # the variant's own cases, and the baseline's for the soils it leaves as they are
            sources = {n: own if n in mine else base for n in names}
            res = {n: src[n] for n, src in sources.items() if n in src}
            got = findings(res, EXPERIMENT_SCALE, spreads)[e.finding - 1] if len(res) == len(names) else None
            changes = change_of(base, own, [n for n in names if n in mine], e.finding, spreads)
            row["variants"].append({"variant": v, "change": VARIANTS[v].change, "baseline": b, "result": got,
                                    "changes": changes,
                                    "outcome": outcome(b[1], got[1], moved(changes), VARIANTS[v].predicts)
                                    if b and got else None})
        rows.append(row)
    return rows


def command(e, flags):
    """The command that runs one experiment into the study's OUT, at the study's density scaling."""
    return f"`postprocess/tillage_runner.py --experiments {e.name}{flags} --np-per-case 1 --out OUT`"


def cases_lines(out):
    """The report's table of every variant's finished cases, and the baseline's figures in the
    paper's form (report_plots, drawn into OUT/experiments/baseline/)."""
    rows = []
    for v in VARIANTS:
        for n, s in sorted(finished_cases(variant_dir(out, v)).items()):
            pitch = (s.get("bed_motion") or {}).get("rotation_rad", [None] * 3)[1]
            rows.append(f"| {v} | {n} | {s.get('particles') or 'n/a'} | {fmt(s['draft_mean_N'])} | {fmt(s['draft_cv'])} | "
                        f"{fmt(s.get('draft_cv_detrended'))} | "
                        f"{fmt(100 * s['draft_drift'] if 'draft_drift' in s else None, '{:+.0f}')} | "
                        f"{fmt(s['disturbed_area_m2'] * 1e4)} | {fmt(s['specific_draft_kPa'])} | "
                        f"{fmt(mm(s, 'path_displacement_m'))} | {fmt(mm(s, 'background_displacement_m'))} | "
                        f"{fmt(1000 * pitch if pitch is not None else None)} | "
                        f"{fmt(s['wall_s'] / 3600 if s.get('wall_s') else None, '{:.2f}')} |")
    if not rows:
        return []
    lines = ["### The experiments' cases", "",
             "| variant | case | particles | draft mean N | CV | fluctuation | drift % | disturbed area cm² | "
             "specific draft kPa | path mm | far field mm | bed pitch mrad | pull wall h |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"] + rows
    lines += ["", "Bed pitch: the rotation about the across-travel axis of the bed's own motion, fitted to the far "
              "field (summary.json `bed_motion`; positive: the top moved along the travel): a bonded bed the tool "
              "tilts as a plate (docs/tillage.md, metrics). Pull wall time on one rank, two pulls side by side.", ""]
    base_dir = variant_dir(out, "baseline")
    for title, name in study_figures(base_dir, finished_cases(base_dir)):
        lines += [f"#### Baseline, half scale: {title}", "",
                  f"![{title}]({os.path.relpath(os.path.join(base_dir, name), out)})", ""]
    return lines


def report_lines(out, full_scale, flags=""):
    """The report's section: for each finding (its verdict in the study), the experiments that
    test its likely reason and what they found; a finding not reproduced without a finished
    experiment is said to be so. flags: the study's runner options an experiment shares
    (its density scaling)."""
    lines = ["## Targeted experiments", "",
             f"Each at bin scale {EXPERIMENT_SCALE:g} (the bin's own radii, 4-10 mm, in a bin and with tools at half size), in the "
             "study's preparation (baseline) and in a variant that changes one thing; both judged against "
             "the baseline's own seed spread (docs/tillage.md, targeted experiments). "
             f"Run them with `postprocess/tillage_runner.py --experiments all{flags} --np-per-case 1 --out OUT`.", ""]
    lines += cases_lines(out)
    for row in results(out):
        e = row["experiment"]
        f, verdict, _ = full_scale[e.finding - 1]
        lines += [f"### {e.name}: finding {e.finding}", "", f"- Finding: {f}. In the study: {verdict}.",
                  f"- Likely reason tested: {e.reason}."]
        for v in row["variants"]:
            lines.append(f"- Variant `{v['variant']}`: {v['change']}.")
            if v["baseline"] is None or v["result"] is None:
                lines.append(f"  - not run or not finished: {command(e, flags)}")
                if verdict == "**not reproduced**":
                    lines.append("  - **the finding is not reproduced and this variant has not run**")
                continue
            lines += [f"  - baseline: {v['baseline'][1]}: {v['baseline'][2]}",
                      f"  - variant: {v['result'][1]}: {v['result'][2]}",
                      f"  - what the change did: {change_text(v['changes'])}",
                      f"  - {v['outcome']}"]
        lines.append("")
    return lines
