"""Tier 1 (unit): the study report (postprocess/clay_workflow/report.py) on synthetic
finished cases whose numbers are chosen to land on each side of the seed spread:
the findings' verdicts, the run-to-run spread, the paper's figures, the wall times,
and that unfinished cases are left out."""
import json
import os
import tempfile

import numpy as np

from clay_checks import check, finish
from clay_workflow.interface import CSV_COLUMNS
from clay_workflow.report import finished_cases, findings, judge, relative_difference, seed_spread, write_report

# mean drafts, N, and CVs: the chisel's two seeds are 10 % apart (the spread); the knife
# is 5 % above the chisel (within it), the cultivator steps are +40 % and +60 % (beyond
# it), the hardpan 30 % above hard-dry (beyond it: the paper found no difference)
CASES = {"cultivator-soft-wet": (1000, 0.30), "cultivator-friable": (1500, 0.35),
         "cultivator-hard-dry": (2800, 0.50), "chisel-hard-dry": (10000, 0.40),
         "chisel-hard-dry-seed1": (11053, 0.45), "knife-hard-dry": (10500, 0.42),
         "combined-hard-dry": (15000, 0.30), "combined-hardpan": (20000, 0.30)}
rng = np.random.default_rng(1)
out = tempfile.mkdtemp(prefix="clay-report-")
for name, (draft, cv) in CASES.items():
    folder = os.path.join(out, "cases", name)
    os.makedirs(folder)
    x = np.linspace(0, 0.5, 251)
    f = draft * (1 + cv * rng.standard_normal(x.size))
    with open(os.path.join(folder, "forces.csv"), "w") as fh:
        fh.write(",".join(CSV_COLUMNS["forces"]) + "\n")
        for i, (xi, fi) in enumerate(zip(x, f)):
            fh.write(f"{i},{xi * 30:.4g},{xi:.6g},{fi:.6g},0,0\n")
    tool, soil = name.split("-", 1)
    soil = soil.split("-seed")[0]
    json.dump({"case": name, "tool": tool, "soil": soil, "seed": 1 if "seed1" in name else 0,
               "draft_mean_N": draft, "draft_std_N": cv * draft, "draft_cv": cv, "vertical_mean_N": 0.0,
               "lateral_mean_N": 0.0, "work_J": draft * 0.5, "disturbed_area_m2": 0.01 * draft / 10000,
               "specific_draft_kPa": 1000.0 if tool != "combined" else 800.0, "particles": 40000,
               "steady_window_m": [0.2, 0.5], "wall_s": 7200.0, "ranks": [2], "bin_wall_s": 1800.0,
               "analytical": {"mckyes_2d_N": 1.0, "mckyes_ali_N": 2.0, "asabe_d497_model_N": 3.0},
               "soil_fragment": f"input/soils/calibrated/{soil}.liggghts",
               "soil_calibration": "stand-in" if soil == "soft-wet" else "calibrated"},
              open(os.path.join(folder, "summary.json"), "w"))
    open(os.path.join(folder, "done"), "w").close()
# a case that has not finished is not in the report
os.makedirs(os.path.join(out, "cases", "knife-hardpan"))
json.dump({"case": "knife-hardpan"}, open(os.path.join(out, "cases", "knife-hardpan", "summary.json"), "w"))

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
path = write_report(out, res, 1.0)
text = open(path).read()
for name in ("fig5_cultivator.png", "fig6_chisel_knife.png", "fig7_combined.png", "energy.png", "drafts.png"):
    check(os.path.getsize(os.path.join(out, name)) > 10000 and name in text, f"{name} is drawn and shown")
check("Total: 18.5 h of wall time for 8 pulls and 5 bins" in text,
      "the wall time: 8 pulls of 2 h and 5 bins (soil, seed) of 0.5 h, each bin once")
check("10.0 % apart" in text and "McKyes 2-D N" in text, "the spread and the analytical columns are in the report")
check("| cultivator-soft-wet | stand-in |" in text and "| chisel-hard-dry | calibrated |" in text
      and "`input/soils/calibrated/soft-wet.liggghts`: stand-in" in text
      and "**1 of the 4 fragments are not calibrated**" in text
      and text.count("not calibrated: cultivator-soft-wet (stand-in)") == 2,
      "each case's soil fragment and its calibration are in the table, a stand-in is flagged")
finish()
