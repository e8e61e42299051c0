"""Tier 1 (unit): the targeted experiments (postprocess/clay_workflow/study/experiments.py) on
synthetic finished cases: what they run (each case once, the baseline with the spread
cases, a pan variant only the hardpan case), the variants' soil fragments as LIGGGHTS and
postprocess/ read them, the verdicts of a variant against its baseline's seed spread, the
report's section (a finished variant, one not run; the table of their cases, the baseline's figures), what
--publish copies, the bins --list names (the
brittle variant's are the baseline's), and the runner's errors for an unknown experiment and a bin length
out of range."""
import os
import subprocess
import sys

import numpy as np

from clay_checks import check, finish, work_dir
from synthetic_cases import write_case
from clay_workflow.study import experiments as ex
from clay_workflow.io.deck_io import read_fragment
from clay_workflow.io.paths import ROOT
from clay_workflow.study.findings import Spreads, finished_cases
from clay_workflow.study.report import write_report
from clay_workflow.study.matrix import COMPACTION_FACTOR, args_bin_dir, bin_dir, bin_fragment, fragment, tool_info, tool_mesh

RUNNER = os.path.join(ROOT, "postprocess", "tillage_runner.py")
rng = np.random.default_rng(2)

# 1. the plan: each case once per variant, the baseline first with the spread cases (seed + 1)
runs = ex.plan(ex.EXPERIMENTS, 0)
check(list(runs)[0] == "baseline" and all(len(set(c)) == len(c) for c in runs.values()),
      f"the baseline first, no case twice in a variant: {list(runs)}")
check(("chisel", "hard-dry", 1) in runs["baseline"] and ("knife", "hard-dry", 1) in runs["baseline"]
      and len(runs["baseline"]) == 9, f"the baseline runs the seven cases and the two spread cases: {runs['baseline']}")
check(runs["pan-top-0.10"] == [("combined", "hardpan", 0)] and runs["long-bin"] ==
      [("chisel", "hard-dry", 0), ("knife", "hard-dry", 0), ("combined", "hard-dry", 0)],
      f"a pan variant runs the hardpan case only; the long bin the three hard-dry subsoilers: {runs['long-bin']}")
check(runs["knife-wide"] == [("knife", "hard-dry", 0)],
      f"the wide knife's variant runs the knife's case only (the chisel is the baseline's): {runs['knife-wide']}")

# 2. the variants' fragments: brittle bonds for every pair, the pan's top moved in hardpan only
work = work_dir("experiments")
brittle = ex.write_soils("brittle", os.path.join(work, "brittle"), ["hard-dry", "soft-wet"])
for soil in ("hard-dry", "soft-wet"):
    got = read_fragment(os.path.join(brittle, f"{soil}.liggghts"))[1]["clayBrittleBond"]
    was = read_fragment(os.path.join(ex.CALIBRATED, f"{soil}.liggghts"))[1]["clayBrittleBond"]
    check(all(v == 1 for row in got for v in row) and any(v == 0 for row in was for v in row)
          and len(got) == len(was), f"{soil}: the brittle copy has clayBrittleBond 1 for all {len(got)}x{len(got)} pairs")
pan = ex.write_soils("pan-top-0.10", os.path.join(work, "pan"), ["hardpan", "hard-dry"])
check(read_fragment(os.path.join(pan, "hardpan.liggghts"))[0]["clayPanTop"] == 0.10
      and read_fragment(os.path.join(ex.CALIBRATED, "hardpan.liggghts"))[0]["clayPanTop"] == 0.15
      and open(os.path.join(pan, "hard-dry.liggghts")).read() ==
      open(os.path.join(ex.CALIBRATED, "hard-dry.liggghts")).read(),
      "the pan variant moves the hardpan fragment's pan top to 0.10 m and leaves hard-dry as it is")
# the floor-anchored variant: the pull deck's anchorFloor set to 1 in every soil's copy,
# nothing else of the fragment changed; the three hard-dry subsoilers
floor = ex.write_soils("floor-anchored", os.path.join(work, "floor"), ["hard-dry"])
floor_vars, floor_props = read_fragment(os.path.join(floor, "hard-dry.liggghts"))
base_vars, base_props = read_fragment(os.path.join(ex.CALIBRATED, "hard-dry.liggghts"))
check(floor_vars.get("anchorFloor") == 1 and "anchorFloor" not in base_vars and floor_props == base_props
      and {k: v for k, v in floor_vars.items() if k != "anchorFloor"} == base_vars
      and runs["floor-anchored"] == runs["long-bin"],
      f"the floor-anchored copy sets anchorFloor {floor_vars.get('anchorFloor')} and changes nothing else; "
      f"it runs the long bin's cases ({runs['floor-anchored']})")
check(ex.write_soils("uncalibrated", os.path.join(work, "u"), ["hard-dry"]) == ex.UNCALIBRATED
      and not os.path.exists(os.path.join(work, "u")), "a variant without extra lines uses its fragments in place")
class Args:  # the runner's options that variant_args reads or keeps
    out, scale, bin_length, soils, travel, seed, compaction = work, 1.0, 1.0, ex.CALIBRATED, 0.5, 0, COMPACTION_FACTOR
va = ex.variant_args(Args(), "long-bin", [("chisel", "hard-dry", 0)], write=False)
check(va.out == os.path.join(work, "experiments", "long-bin") and va.study_out == work and va.scale == 0.5
      and va.bin_length == ex.LONG_BIN and va.travel == 0.5 and Args.scale == 1.0,
      "a variant runs in OUT/experiments/<variant> at half scale with its bin length, paused by the study's OUT/STOP, "
      "the run's own options untouched")
vb = ex.variant_args(Args(), "brittle", [("cultivator", "soft-wet", 0)], write=False)
check(args_bin_dir(vb, "soft-wet", 0) == bin_dir(ex.variant_dir(work, "baseline"), "soft-wet", 0.5)
      and bin_fragment(vb, "soft-wet") == os.path.join(ex.CALIBRATED, "soft-wet.liggghts")
      and fragment(vb, "soft-wet") == os.path.join(ex.variant_dir(work, "brittle"), "soils", "soft-wet.liggghts")
      and args_bin_dir(va, "hard-dry", 0) == bin_dir(va.out, "hard-dry", 0.5, length=ex.LONG_BIN)
      and bin_fragment(va, "hard-dry") == fragment(va, "hard-dry"),
      "the brittle variant pulls with its fragment through the baseline's bins, built from the baseline's; "
      "another variant builds its own bins from its own fragments")
vk = ex.variant_args(Args(), "knife-wide", [("knife", "hard-dry", 0)], write=False)
check(tool_mesh(vk, "knife") == "knife-wide" and tool_mesh(vk, "chisel") == "chisel"
      and tool_mesh(Args(), "knife") == "knife" and tool_mesh(va, "knife") == "knife"
      and args_bin_dir(vk, "hard-dry", 0) == bin_dir(ex.variant_dir(work, "baseline"), "hard-dry", 0.5)
      and fragment(vk, "hard-dry") == os.path.join(ex.CALIBRATED, "hard-dry.liggghts"),
      "the wide knife's variant pulls the knife with the knife-wide mesh, the calibrated fragment, through the "
      "baseline's bins; every other run pulls each tool with its own mesh")
wide, knife = tool_info()["knife-wide"], tool_info()["knife"]
check(wide["working_width_m"] == tool_info()["chisel"]["working_width_m"] == 0.020 and knife["working_width_m"] == 0.008
      and {k: v for k, v in wide["parameters"].items() if not k.endswith("_width")}
      == {k: v for k, v in knife["parameters"].items() if not k.endswith("_width")},
      "the wide knife is the knife at the chisel's working width, its rake, edge and depth as the knife's")
check(os.path.basename(bin_dir(work, "hard-dry", 0.5, length=2.5)) == "hard-dry-s0.5-len2.5"
      and os.path.basename(bin_dir(work, "hard-dry", 0.5)) == "hard-dry-s0.5",
      "a long bin's folder name carries its length factor, the paper's length does not")

# 3. verdicts: the full-scale study and the half-scale baseline find the knife within the
# spread of the chisel (not significant), the long bin puts it 14 % above (beyond the
# baseline's 10 %: reproduced); the hardpan case is 30 % above hard-dry (not reproduced),
# and with the pan's top at 0.10 m within 3 %; the pan-top-0.20 variant has not run
study = {"chisel-hard-dry": (10000, 0.4), "chisel-hard-dry-seed1": (11053, 0.45), "knife-hard-dry": (10500, 0.42),
         "combined-hard-dry": (15000, 0.3), "combined-hardpan": (20000, 0.3)}
out = os.path.join(work, "study")
for name, (d, cv) in study.items():
    write_case(out, name, d, cv, rng)
    write_case(ex.variant_dir(out, "baseline"), name, d / 4, cv, rng)
for name, d in (("chisel-hard-dry", 2000), ("knife-hard-dry", 2300), ("combined-hard-dry", 3600)):
    write_case(ex.variant_dir(out, "long-bin"), name, d, 0.3, rng)
write_case(ex.variant_dir(out, "pan-top-0.10"), "combined-hardpan", 3870, 0.3, rng)
# the wide knife 3,000 N against the baseline's chisel, 2,500 N (+18 %, beyond the 10 % spread, within
# the "slightly more" of 25 %): reproduced, where the baseline's knife (2,625 N, +5 %) is not significant
write_case(ex.variant_dir(out, "knife-wide"), "knife-hard-dry", 3000, 0.3, rng)
rows = {r["experiment"].name: r for r in ex.results(out)}
cw = rows["bin-walls-chisel-knife"]["variants"][0]
check(cw["baseline"][1] == "**not significant**" and cw["result"][1] == "**reproduced**"
      and "supported" in cw["outcome"], f"the long bin: {cw['baseline'][1]} -> {cw['result'][1]}: {cw['outcome']}")
kw = rows["knife-width"]["variants"][0]
check(kw["baseline"][1] == "**not significant**" and kw["result"][1] == "**reproduced**"
      and kw["result"][2].startswith("chisel 2.5e+03 N, knife 3e+03 N (+18 % of their mean")
      and [c[0] for c in kw["changes"]] == ["knife-hard-dry"] and "supported" in kw["outcome"],
      f"the wide knife against the baseline's chisel: {kw['baseline'][1]} -> {kw['result'][1]} "
      f"({kw['result'][2]}): {kw['outcome']}")
pd = {v["variant"]: v for v in rows["pan-depth"]["variants"]}
check(pd["pan-top-0.10"]["baseline"][1] == "**not reproduced**" and pd["pan-top-0.10"]["result"][1] == "**reproduced**"
      and "hardpan 3.87e+03 N, hard-dry 3.75e+03 N" in pd["pan-top-0.10"]["result"][2],
      f"the pan variant's hardpan case with the baseline's hard-dry one: {pd['pan-top-0.10']['result']}")
check(pd["pan-top-0.20"]["result"] is None, "a variant that has not run has no verdict")
check(rows["soil-parameters"]["variants"][0]["baseline"] is None, "an experiment whose baseline cases are missing: none")
check(all(want in ex.outcome(b, v) for b, v, want in (
          ("**reproduced**", "**reproduced**", "holds with and without"),
          ("**not significant**", "**not significant**", "cannot tell"),
          ("**not reproduced**", "**not reproduced**", "not the reason"),
          ("**not reproduced**", "**not significant**", "moves the verdict"))),
      "an unchanged verdict is read by what it is: a finding that holds, one the spread hides, one not reproduced")
check("cannot tell" in ex.outcome("**not reproduced**", "**reproduced**", moved=False)
      and "against the reason's prediction" in ex.outcome("**not reproduced**", "**reproduced**", True,
                                                          "**not reproduced**")
      and "consistent with it, not a test" in ex.outcome("**not reproduced**", "**not reproduced**", True,
                                                          "**not reproduced**")
      and ex.VARIANTS["pan-top-0.20"].predicts == "**not reproduced**"
      and ex.VARIANTS["pan-top-0.10"].predicts == "**reproduced**",
      "a verdict that flips while no case moved beyond the spread cannot tell; a control variant (the pan "
      "deeper) that reproduces the finding goes against the reason, one that does not is consistent, no test")
base = {"combined-hardpan": {"draft_mean_N": 5000.0}, "cultivator-hard-dry": {"draft_cv_detrended": 0.35}}
sp = Spreads(draft=0.1, specific=0.2, fluctuation=0.05)
near = ex.change_of(base, {"combined-hardpan": {"draft_mean_N": 4700.0}}, ["combined-hardpan"], 5, sp)
far = ex.change_of(base, {"cultivator-hard-dry": {"draft_cv_detrended": 0.45}}, ["cultivator-hard-dry"], 2, sp)
check(not ex.moved(near) and ex.moved(far) and abs(far[0][4] - 0.10) < 1e-12
      and "fluctuation 0.35 → 0.45 (+0.100 against a seed spread of 0.05)" in ex.change_text(far),
      f"what a change did, against the spread: a draft 6 % off within 10 %, a fluctuation 0.10 up beyond 0.05 "
      f"({ex.change_text(near)}; {ex.change_text(far)})")
text = open(write_report(out, finished_cases(out), 1.0)).read()
section = text[text.index("## Targeted experiments"):]
check("### pan-depth: finding 5" in section and "In the study: **not reproduced**" in section
      and "the reason is supported" in section
      and "what the change did: combined-hardpan draft 5e+03 → 3.87e+03 N (-25 % of their mean against a seed spread of 10 %)" in section
      and "### The experiments' cases" in section and "| long-bin | chisel-hard-dry | 40000 | 2e+03 | 0.3 | 0.3 | +0 |" in section
      and "(experiments/baseline/fig6_chisel_knife.png)" in section
      and section.count("**the finding is not reproduced and this variant has not run**") == 1
      and "--experiments pan-depth --mass-scale 9 --np-per-case 1 --out OUT" in section,
      "the report: each experiment under its finding, the finished ones with their verdicts, the missing "
      "pan variant flagged with the command that runs it")

# 4. publishing the study (tillage_runner.py --publish): the report, its plots, the cases' and
# variants' small files, never a restart or a VTK dump, and every link of the report resolves
for big in ("checkpoint.100.restart", "particles_100.vtk", "screen.txt"):
    open(os.path.join(out, "cases", "chisel-hard-dry", big), "w").close()
for case in (os.path.join(out, "cases", "chisel-hard-dry"), os.path.join(ex.variant_dir(out, "long-bin"), "cases",
                                                                          "knife-hard-dry")):
    open(os.path.join(case, "paraview.png"), "w").close()
os.makedirs(os.path.join(out, "bins", "hard-dry-s1"))
for name in ("soilbin.restart", "soilbin_info.liggghts", "packing.txt", "fragment.sha256"):
    open(os.path.join(out, "bins", "hard-dry-s1", name), "w").close()
with open(os.path.join(out, "bins", "hard-dry-s1", "build_wall_s.txt"), "w") as f:
    f.write("900.0 2 0.10 0.10 0.10\n")
os.makedirs(os.path.join(out, "bins", "hard-dry-s1-seed1"))  # under way: only its fragment stamp yet
open(os.path.join(out, "bins", "hard-dry-s1-seed1", "fragment.sha256"), "w").close()
dest = os.path.join(work, "published")
p = subprocess.run([sys.executable, RUNNER, "--out", out, "--publish", dest], capture_output=True, text=True)
copied = sorted(os.path.relpath(os.path.join(d, f), dest) for d, _, fs in os.walk(dest) for f in fs)
check(p.returncode == 0 and "report.md" in copied and "cases/chisel-hard-dry/forces.csv" in copied
      and "experiments/long-bin/cases/knife-hard-dry/summary.json" in copied
      and "bins/hard-dry-s1/soilbin_info.liggghts" in copied and "bins/hard-dry-s1/build_wall_s.txt" in copied
      and not any(f.startswith("bins/hard-dry-s1-seed1/") for f in copied)
      and "cases/chisel-hard-dry/paraview.png" in copied
      and "experiments/long-bin/cases/knife-hard-dry/loosening.png" in copied
      and "experiments/baseline/fig6_chisel_knife.png" in copied
      and "experiments/long-bin/cases/knife-hard-dry/paraview.png" not in copied
      and not any(f.endswith((".restart", ".vtk")) or f.endswith("screen.txt") for f in copied),
      f"--publish copies {len(copied)} files, no restart, VTK dump or log, and no experiment's ParaView "
      f"picture (exit {p.returncode}; {p.stderr[-200:]})")

# the same bin built again (a new machine's study, beside other work): the first build's
# record stays published; a bin of another packing replaces it
with open(os.path.join(out, "bins", "hard-dry-s1", "build_wall_s.txt"), "w") as f:
    f.write("2400.0 2 3.90 3.90 3.90\n")
subprocess.run([sys.executable, RUNNER, "--out", out, "--publish", dest], capture_output=True, text=True)
kept = open(os.path.join(dest, "bins", "hard-dry-s1", "build_wall_s.txt")).read()
with open(os.path.join(out, "bins", "hard-dry-s1", "packing.txt"), "w") as f:
    f.write("# another packing\n")
subprocess.run([sys.executable, RUNNER, "--out", out, "--publish", dest], capture_output=True, text=True)
replaced = open(os.path.join(dest, "bins", "hard-dry-s1", "build_wall_s.txt")).read()
check(kept.startswith("900.0 ") and replaced.startswith("2400.0 "),
      f"a rebuild of the same packing keeps the published build time, another packing replaces it "
      f"({kept.strip()!r}, then {replaced.strip()!r})")

os.remove(os.path.join(out, "cases", "knife-hard-dry", "loosening.png"))
p = subprocess.run([sys.executable, RUNNER, "--out", out, "--publish", os.path.join(work, "again")],
                   capture_output=True, text=True)
check(p.returncode != 0 and "cases/knife-hard-dry/loosening.png" in p.stderr,
      f"a plot the report links and OUT lacks stops --publish with its name (exit {p.returncode})")

# 5. --list names each run's bin: the brittle variant's are the baseline's
p = subprocess.run([sys.executable, RUNNER, "--out", work, "--experiments", "brittle-bonds", "--list"],
                   capture_output=True, text=True)
listed = [line.split() for line in p.stdout.splitlines() if line.startswith("brittle/")]
check(p.returncode == 0 and len(listed) == 2 and all(
          line[-1] == bin_dir(ex.variant_dir(work, "baseline"), line[1].split(":")[1], 0.5) for line in listed),
      f"--list: the brittle variant's runs pull through the baseline's bins ({listed})")

# 5b. one pool over every variant: every bin folder built once (11: the baseline 5, uncalibrated 3,
# the long bin 1, the pans 2; the brittle and floor-anchored variants' are the
# baseline's, and so are the wide knife's), all of them before the first pull, then every planned pull, the
# baseline's first
from clay_workflow.study import runner
events = []
runner.build_bin = lambda a, s, seed: events.append(("bin", args_bin_dir(a, s, seed)))
runner.run_case = lambda a, t, s, seed: (events.append(("pull", os.path.basename(a.out), t, s, seed)),
                                         (f"{t}-{s}", {}))[1]
class RunArgs(Args):  # noqa: E302 (the runner's options run_experiments reads besides)
    out, bins_only = os.path.join(work, "pool"), False
rc = ex.run_experiments(RunArgs(), ex.EXPERIMENTS, runner.run_tasks, 2)
bins = [e[1] for e in events if e[0] == "bin"]
pulls = [e[1:] for e in events if e[0] == "pull"]
planned = [(v, *c) for v, cases in ex.plan(ex.EXPERIMENTS, 0).items() for c in cases]
check(rc == 0 and len(bins) == len(set(bins)) == 11 and events.index(("bin", bins[-1])) < events.index(("pull", *pulls[0]))
      and not any(v in b for b in bins for v in ("brittle", "floor-anchored", "knife-wide"))
      and sorted(pulls) == sorted(planned)
      and pulls[0][0] == "baseline",
      f"one pool: {len(bins)} bins, each once and none a variant pulling through the baseline's, before {len(pulls)} pulls "
      f"(planned {len(planned)}), the baseline's first")

# 6. the runner's errors
for argv, want in ((["--experiments", "walls"], "unknown experiment walls"),
                   (["--bin-length", "0.5", "--exe", "/bin/true"], "--bin-length = 0.5: the bin length over 650 mm x "
                                                                    "scale, -, must be in [1, 4]")):
    p = subprocess.run([sys.executable, RUNNER, "--out", work] + argv, capture_output=True, text=True)
    check(p.returncode == 2 and want in p.stderr and len(p.stderr.splitlines()) == 1, f"{' '.join(argv)}: exit {p.returncode}, '{p.stderr.strip()[-120:]}'")
finish()
