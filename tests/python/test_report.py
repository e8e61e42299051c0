"""Tier 1 (unit): the study report (postprocess/clay_workflow/study/report.py) on synthetic
finished cases whose numbers are chosen to land on each side of the seed spread:
the findings' verdicts, the run-to-run spread, the paper's figures, the wall times,
and that unfinished cases are left out."""
import json
import os

import numpy as np

from clay_checks import check, finish, work_dir
from synthetic_cases import write_case
from clay_workflow.study.runner import processor_grids
from clay_workflow.io.paths import ROOT
from clay_workflow.study.findings import (SPREAD_SD_FACTOR, finished_cases, findings, judge, relative_difference,
                                         repo_relative, seed_spread, spread_rule)
from clay_workflow.study.report import count_of, soil_lines, wall_time_lines, write_report

# mean drafts, N, and CVs: the chisel's two seeds are 10 % apart (the spread); the knife
# is 5 % above the chisel (within it), the cultivator steps are +40 % and +60 % (beyond
# it), the hardpan 30 % above hard-dry (beyond it: the paper found no difference)
CASES = {"cultivator-soft-wet": (1000, 0.30), "cultivator-friable": (1500, 0.35),
         "cultivator-hard-dry": (2800, 0.50), "chisel-hard-dry": (10000, 0.40),
         "chisel-hard-dry-seed1": (11053, 0.45), "knife-hard-dry": (10500, 0.42),
         "combined-hard-dry": (15000, 0.30), "combined-hardpan": (20000, 0.30)}
rng = np.random.default_rng(1)
out = work_dir("report")
for name, (draft, cv) in CASES.items():
    write_case(out, name, draft, cv, rng)
# a case that has not finished is not in the report
os.makedirs(os.path.join(out, "cases", "knife-hardpan"))
json.dump({"case": "knife-hardpan"}, open(os.path.join(out, "cases", "knife-hardpan", "summary.json"), "w"))

# the processor grid as LIGGGHTS prints it to a case's screen.txt (every segment appends):
# the chisel's two segments on the x cut, every other case on the y cut
for name in CASES:
    folder = os.path.join(out, "cases", name)
    grid = "2 by 1 by 1" if name == "chisel-hard-dry" else "1 by 2 by 1"
    with open(os.path.join(folder, "screen.txt"), "w") as fh:
        fh.write(f"LIGGGHTS (Version)\n  {grid} MPI processor grid\nLIGGGHTS (Version)\n  {grid} MPI processor grid\n")
    summary = json.load(open(os.path.join(folder, "summary.json")))
    summary["processor_grids"] = processor_grids(folder)
    json.dump(summary, open(os.path.join(folder, "summary.json"), "w"))
check(processor_grids(os.path.join(out, "cases", "chisel-hard-dry")) == ["2x1x1"]
      and processor_grids(os.path.join(out, "cases", "knife-hardpan")) is None,
      "a case's processor grid is read off its screen.txt, None without one")

res = finished_cases(out)
check(sorted(res) == sorted(CASES), f"finished cases only: {sorted(res)}")
spread, pairs = seed_spread(res)
check(abs(spread - relative_difference(10000, 11053)) < 1e-12 and len(pairs) == 1,
      f"the seed spread is the chisel's two bins: {100 * spread:.2f} % from {pairs}")
check(judge(0.05, 0.1, lambda x: x > 0) == "**not significant**" and judge(0.2, 0.1, lambda x: x > 0) ==
      "**reproduced**" and judge(-0.2, 0.1, lambda x: x > 0) == "**not reproduced**"
      and judge(0.05, None, lambda x: x > 0) == "**reproduced**",
      "a difference within the spread is not significant; beyond it, it is judged by its sign")
v = {f: verdict for f, verdict, _ in findings(res, 1.0)}
want = {"Cultivator draft rises from soft-wet to friable to hard-dry, by about 0.25 kN per step": "**reproduced**",
        "Larger force fluctuation in hard-dry soil": "**reproduced**",
        "Chisel and knife subsoilers need close drafts, the knife slightly more": "**not significant**",
        "The combined subsoiler needs more draft but less specific draft than the chisel": "**reproduced**",
        "About the same draft in the hardpan profile as in fully hard soil": "**not reproduced**"}
for f, verdict in want.items():
    check(v.get(f) == verdict, f"{f}: {v.get(f)} (expected {verdict})")
# a path the report names: relative to the checkout it lies in (this one, or another: a study
# run from a snapshot clone publishes into the main checkout), as given outside any
other = work_dir("checkout")
os.makedirs(os.path.join(other, ".git"))
published = os.path.join(other, "docs", "results", "full-scale", "cases", "chisel-hard-dry")
check(repo_relative(published) == os.path.join("docs", "results", "full-scale", "cases", "chisel-hard-dry")
      and repo_relative(os.path.join(ROOT, "docs", "results")) == os.path.join("docs", "results")
      and repo_relative("/") == "/",
      f"paths relative to their own checkout's root ({repo_relative(published)}), as given outside one")
# a difference is written over the two values' mean with the plain ratio beside it: the
# combined's 15 kN against the chisel's 10 kN is +40 % of their mean, 1.5 times
numbers = {f: text for f, _, text in findings(res, 1.0)}
f4_text = numbers["The combined subsoiler needs more draft but less specific draft than the chisel"]
check("(+40 % of their mean, ×1.50; seed spread 10 %)" in f4_text,
      f"finding 4's draft difference over the mean and as a ratio: {f4_text}")
# finding 5's line gives its criterion as a criterion, apart from the difference: the hardpan
# 20 kN against 15 kN is +29 % of their mean, beyond the 10 % spread
f5_text = numbers["About the same draft in the hardpan profile as in fully hard soil"]
check(f5_text.endswith("(+29 % of their mean, ×1.33); 'about the same' read as a difference within the seed "
                       "spread 10 %"), f"finding 5's numbers and its criterion: {f5_text}")
# finding 3 is judged in every bin both tools were pulled through: a knife 8 kN in the second
# seed's bin (-32 % of the mean from that bin's chisel, beyond the spread its own pair makes,
# 27 %) is not reproduced, though the first seed's pair is within the spread
both = dict(res, **{"knife-hard-dry-seed1": dict(res["knife-hard-dry"], case="knife-hard-dry-seed1",
                                                 draft_mean_N=8000.0)})
f3 = [x for x in findings(both, 1.0) if x[0].startswith("Chisel and knife")][0]
check(f3[1] == "**not reproduced**" and "in the bin of seed 1: chisel 1.11e+04 N, knife 8e+03 N (-32 % of their mean" in f3[2]
      and f3[2].startswith("chisel 1e+04 N, knife 1.05e+04 N (+5 % of their mean") and "seed spread 27 %" in f3[2],
      f"finding 3 over both seeds' pairs: {f3[1]}, {f3[2]}")
# the specific draft is judged against its own seed spread: with the chisel's second bin at
# 1,300 kPa (26 % from 1,000) the combined subsoiler's 800 kPa (-22 %) is within it
noisy = dict(res, **{"chisel-hard-dry-seed1": dict(res["chisel-hard-dry-seed1"], specific_draft_kPa=1300.0)})
f4 = [x for x in findings(noisy, 1.0) if x[0].startswith("The combined subsoiler")][0]
check(f4[1] == "**not significant**" and "its seed spread 26 %" in f4[2] and "seed spread 10 %" in f4[2],
      f"finding 4's specific draft against the specific draft's seed spread: {f4[1]}, {f4[2]}")
check(seed_spread(dict(noisy, **{"chisel-hard-dry-seed1": dict(res["chisel-hard-dry-seed1"],
                                                                 specific_draft_kPa=float("nan"))}),
                  "specific_draft_kPa") == (None, []),
      "a specific draft that is not a number gives no spread (not a NaN spread)")
# the fluctuation finding is judged about the draft's trend: a hard-dry draft that climbs (CV
# 0.50, against soft-wet's 0.30) but fluctuates less about its trend (0.20) is not reproduced
climbing = dict(res, **{"cultivator-hard-dry": dict(res["cultivator-hard-dry"], draft_cv_detrended=0.20,
                                                       draft_drift=1.1)})
f2 = [x for x in findings(climbing, 1.0) if x[0] == "Larger force fluctuation in hard-dry soil"][0]
check(f2[1] == "**not reproduced**" and "soft-wet 0.3, hard-dry 0.2" in f2[2] and "+110 %" in f2[2],
      f"finding 2 on the fluctuation about the trend, not the CV: {f2[1]}, {f2[2]}")
old_summary = {n: {k: v for k, v in s.items() if k != "draft_cv_detrended"} for n, s in res.items()}
f2 = [x for x in findings(old_summary, 1.0) if x[0] == "Larger force fluctuation in hard-dry soil"][0]
check(f2[1] == "not judged" and "recompute" in f2[2],
      f"a summary written before the fluctuation was measured is not judged on its CV: {f2[1]}")
path = write_report(out, res, 1.0)
text = open(path).read()
for name in ("fig5_cultivator.png", "fig6_chisel_knife.png", "fig7_combined.png", "energy.png", "drafts.png"):
    check(os.path.getsize(os.path.join(out, name)) > 10000 and name in text, f"{name} is drawn and shown")
check("Total: 18.5 h of wall time for 8 pulls and 5 bins" in text,
      "the wall time: 8 pulls of 2 h and 5 bins (soil, seed) of 0.5 h, each bin once")
one = {n: s for n, s in res.items() if n == "chisel-hard-dry"}
check(count_of(1, "bin") == "1 bin" and "for 1 pull and 1 bin (each" in wall_time_lines(one)[-1],
      f"a total of one pull and one bin is singular: {wall_time_lines(one)[-1]}")
check("smaller than 10.0 % in draft, 0.0 % in specific draft or 0.05 in fluctuation is not significant" in text,
      "the spread section gives the draft's, the specific draft's and the fluctuation's spreads")
check("10.0 % of their mean apart" in text and "McKyes 2-D N" in text and "| 40 | 6 | 1 | 2 | 3 |" in text, "the spread, the path and far-field displacements (mm) and the analytical columns are in the report")
check("| cultivator-soft-wet | stand-in |" in text and "| chisel-hard-dry | calibrated |" in text
      and "`input/soils/calibrated/soft-wet.liggghts`: stand-in" in text
      and "**1 of the 4 fragments is not calibrated**" in text
      and text.count("not calibrated: cultivator-soft-wet (stand-in)") == 2,
      "each case's soil fragment and its calibration are in the table, a stand-in is flagged")
two_off = {"a": {"soil_fragment": "a.liggghts", "soil_calibration": "stand-in"},
           "b": {"soil_fragment": "b.liggghts", "soil_calibration": "uncalibrated"}}
check("**2 of the 2 fragments are not calibrated**" in "\n".join(soil_lines(two_off)),
      "two fragments not calibrated take the plural")
check("--scale 1 --travel 0.5 --mass-scale 9 --np-per-case 2 --jobs 1 --dx-checkpoint 0.025 --pull-var px=1 "
      "--pull-var py=2 --out OUT --cases chisel:hard-dry" in text
      and "ran on another one: chisel-hard-dry (2x1x1)." in text and "| chisel-hard-dry | 2.00 | 2 (2x1x1) |" in text and "--slurm" in text and "--experiments all --mass-scale 9" in text
      and "density scaling F = 9 in every pull" in text and "`scripts/fullscale-study.sh OUT`" in text,
      "the report says how to rerun a case, the matrix, its SLURM arrays, the experiments and the full-scale "
      "study, on the grid of most cases, and which case ran on another")
# three seeds: the spread is a standard deviation. The chisel in a third bin at 10,500 N and the
# knife in two more: the pooled standard deviation of each pull over its case's mean, times 2 sqrt 2
three_dir = work_dir("report-three")
for name, (draft, cv) in CASES.items():
    write_case(three_dir, name, draft, cv, rng)
for name, draft in (("chisel-hard-dry-seed2", 10500.0), ("knife-hard-dry-seed1", 10200.0),
                    ("knife-hard-dry-seed2", 11000.0)):
    write_case(three_dir, name, draft, 0.4, rng)
three = finished_cases(three_dir)
groups = [[10000.0, 11053.0, 10500.0], [10500.0, 10200.0, 11000.0]]
sq = sum(sum((x / (sum(g) / 3) - 1) ** 2 for x in g) for g in groups)
want_spread = SPREAD_SD_FACTOR * (sq / 4) ** 0.5
got, pairs3 = seed_spread(three)
check(abs(got - want_spread) < 1e-12 and len(pairs3) == 4 and abs(SPREAD_SD_FACTOR - 2 * 2 ** 0.5) < 1e-15,
      f"three seeds: 2 sqrt 2 times the pooled standard deviation, {100 * got:.2f} % (want {100 * want_spread:.2f} %)")
check("pooled standard deviation" in spread_rule(three) and "chisel-hard-dry: 3 seeds" in spread_rule(three)
      and "largest difference" in spread_rule(res),
      f"the report says which rule made the spread: {spread_rule(three)!r}")
text3 = open(write_report(three_dir, three, 1.0)).read()
check("- chisel-hard-dry in bins of 3 seeds: mean draft 1.05e+04 N" in text3 and "The spread is 2.83 (2√2) times" in text3,
      "the spread section gives each three-seed case's mean and standard deviation and the rule")
finish()
