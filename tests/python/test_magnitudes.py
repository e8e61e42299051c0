"""Tier 1 (unit): the study report's magnitudes, bed and before-and-after sections
(postprocess/clay_workflow/study/magnitudes.py) on synthetic finished cases: each draft over
McKyes-Ali and ASABE D497 and the 0.5-1.5 band, the cultivator's steps scaled to the paper's
bin, the far field over the path with the bed's pitch and lift, a plate-moving bed named in
the findings it enters, and an earlier study set beside this one."""
import json
import math
import os

import numpy as np

from clay_checks import check, finish, work_dir
from synthetic_cases import write_case
from clay_workflow.study.findings import PLATE, findings, finished_cases, study_cases
from clay_workflow.study.magnitudes import (BAND, bed_rows, comparison_lines, cultivator_steps_kn,
                                            magnitude_lines, magnitude_rows, plate_cases)
from clay_workflow.study.report import write_report

# McKyes-Ali is 2.0 N and ASABE 3.0 N in every synthetic case (synthetic_cases.write_case)
CASES = {"cultivator-soft-wet": 1.0, "cultivator-friable": 2.5, "cultivator-hard-dry": 4.0,
         "chisel-hard-dry": 2.8, "chisel-hard-dry-seed1": 3.2, "knife-hard-dry": 3.0,
         "combined-hard-dry": 5.0, "combined-hardpan": 5.2}


def write_study(out, drafts, far_of=None):
    rng = np.random.default_rng(2)
    for name, draft in drafts.items():
        folder = write_case(out, name, draft, 0.2, rng)
        if far_of and name in far_of:
            path = os.path.join(folder, "summary.json")
            s = json.load(open(path))
            s["background_displacement_m"] = far_of[name]
            s["bed_motion"] = {"displacement_at_path_m": [0.001, 0.0, 0.0035], "rotation_rad": [0.0, 0.01, 0.0]}
            json.dump(s, open(path, "w"))
    return finished_cases(out)


after_dir = work_dir("magnitudes")
# the combined subsoiler's bed moves as a plate: its far field 12 mm of the path's 40 mm
res = write_study(after_dir, CASES, far_of={"combined-hard-dry": 0.012})

rows = {r[0]: r for r in magnitude_rows(res)}
check(abs(rows["chisel-hard-dry"][3] - 1.4) < 1e-12 and abs(rows["chisel-hard-dry"][5] - 2.8 / 3.0) < 1e-12,
      f"draft over McKyes-Ali and over ASABE: {rows['chisel-hard-dry'][3]:.3f}, {rows['chisel-hard-dry'][5]:.3f}")
check(BAND == (0.5, 1.5) and rows["chisel-hard-dry"][6] is True and rows["cultivator-hard-dry"][6] is False
      and rows["cultivator-soft-wet"][6] is True,
      "the 0.5-1.5 band: 1.4 and 0.5 in it, 2.0 out of it")
text = "\n".join(magnitude_lines(res, 0.5))
check("4 of 8 cases within 0.5-1.5 times McKyes-Ali" in text and "| cultivator-hard-dry | 4 | 2 | 2.00 | 3 | 1.33 | **no** |" in text,
      "the magnitudes table and its count")
steps = cultivator_steps_kn(res, 0.5)
check(steps and all(abs(a - b) < 1e-12 for a, b in zip(steps, [1.5 / 0.25 / 1000, 1.5 / 0.25 / 1000])),
      f"the cultivator's steps scaled to the paper's bin by 1/s^2: {steps} kN")
check("times the paper's 0.25 kN" in text, "the steps are set against the paper's 0.25 kN")
check(cultivator_steps_kn({k: v for k, v in res.items() if k != "cultivator-friable"}, 1.0) is None,
      "no steps without the three cultivator cases")

bed = {r[0]: r for r in bed_rows(res)}
check(abs(bed["combined-hard-dry"][3] - 0.3) < 1e-12 and bed["combined-hard-dry"][6] is True
      and bed["chisel-hard-dry"][6] is False and PLATE == 0.20,
      "far field over path: 30 % moves as a plate, 15 % does not")
check(abs(bed["combined-hard-dry"][4] - math.degrees(0.01)) < 1e-12 and abs(bed["combined-hard-dry"][5] - 3.5) < 1e-12
      and bed["chisel-hard-dry"][4] is None,
      f"pitch (about y) and lift (z at the path) of the fitted bed motion: {bed['combined-hard-dry'][4:6]}")
check(plate_cases(res) == {"combined-hard-dry": 0.3}, f"the plate-moving cases: {plate_cases(res)}")
judged = {f: num for f, _, num in findings(res, 1.0)}
plate_note = "bed moved as a plate: combined-hard-dry (far field 30 % of the path)"
entering = sorted(f for f, num in judged.items() if plate_note in num)
check(entering == ["About the same draft in the hardpan profile as in fully hard soil",
                   "The combined subsoiler needs more draft but less specific draft than the chisel"],
      f"the plate-moving case is named in the two findings it enters (4 and 5), in no other: {entering}")

# an earlier study: drafts four times these; published folders have no 'done' markers
before_dir = work_dir("magnitudes-before")
write_study(before_dir, {n: 4 * d for n, d in CASES.items()})
for name in CASES:
    os.remove(os.path.join(before_dir, "cases", name, "done"))
before = study_cases(before_dir)
check(sorted(before) == sorted(CASES) and not finished_cases(before_dir),
      "an earlier study is read from its summaries, without 'done' markers")
lines = comparison_lines(res, before, "the earlier study", findings(res, 1.0), findings(before, 1.0))
row = [l for l in lines if l.startswith("| chisel-hard-dry |")][0]
check("| 11.2 | 2.8 | -120 %, ×0.25 | 5.60 | 1.40 |" in row, f"a case before and after: {row}")
check(sum(1 for l in lines if l.startswith("| Cultivator draft rises")) == 1,
      "each finding's verdict before and after")
path = write_report(after_dir, res, 1.0, before_dir)
report = open(path).read()
check("## Magnitudes" in report and "## The bed" in report and "## Before and after" in report
      and os.path.getsize(os.path.join(after_dir, "drafts_vs_mckyes_ali.png")) > 10000
      and "![drafts against McKyes-Ali](drafts_vs_mckyes_ali.png)" in report,
      "the report has the magnitudes with their figure, the bed, and the comparison")
check("## Before and after" not in open(write_report(after_dir, res, 1.0)).read(),
      "no comparison without an earlier study")
finish()
