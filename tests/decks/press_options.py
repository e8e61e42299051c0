#!/usr/bin/python3
"""Tier 3: the shared preparation's press options (input/common/press.liggghts), on the
coarse UCS specimen (4 mm spheres) pressed to its stress (the force criterion):
- pressSteadyTo 0.9 and pressLiftFree 1 reach the same stress (within 2 %) in fewer chunks
  than LIGGGHTS' servo alone, and lift the platen until it carries no force, by less than
  the fixed distance the default lifts it;
- the default neither changes the servo's ratio nor lifts in steps (its log says neither);
- a pressSteadyTo or a pressLiftFree out of its range stops with an error naming it and its
  range before the press starts.

usage: press_options.py build/liggghts-clay
"""
import math
import os
import re
import subprocess
import sys

from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SPECIMEN_DIAMETER_M = 0.05  # the UCS deck's D


def prepare(name, extra):
    out = work_dir("press-options-" + name)
    p = subprocess.run([sys.argv[1], "-in", "input/ucs/ucs.liggghts", "-var", "r", "0.004", "-var", "out", out,
                        "-var", "compress", "0", "-var", "compactionDensityRatio", "0", "-echo", "none",
                        "-log", "none"] + extra, cwd=ROOT, capture_output=True, text=True, errors="replace")
    return p.returncode, p.stdout + p.stderr


def press(text):
    """(chunks, stress stopped at in kPa, lifted by in mm or None, the fixed distance in mm or None)"""
    chunks = len(re.findall(r"UCS: compacting: platen force", text))
    stress = float(re.search(r"UCS: compacting: stopped at ([0-9.eE+-]+) kPa", text).group(1))
    lift = re.search(r"lifted off by ([0-9.eE+-]+) mm \(the fixed distance: ([0-9.eE+-]+) mm\), platen force ([0-9.eE+-]+) N",
                     text)
    return chunks, stress, (float(lift.group(1)), float(lift.group(2)), float(lift.group(3))) if lift else None


rc0, default = prepare("default", [])
rc1, quick = prepare("steady", ["-var", "pressSteadyTo", "0.9", "-var", "pressLiftFree", "1"])
if not check(rc0 == 0 and rc1 == 0, "the coarse specimen is prepared with the default press and with both options"):
    print(default[-1500:], quick[-1500:])
else:
    c0, s0, lift0 = press(default)
    c1, s1, lift1 = press(quick)
    print(f"default: {c0} chunks to {s0:.0f} kPa; steady and lifted until free: {c1} chunks to {s1:.0f} kPa, "
          f"lift {lift1}")
    check(c1 < 0.8 * c0 and abs(s1 - s0) <= 0.02 * s0,
          "the steady approach reaches the same stress (2 %) in fewer than 0.8 times the servo's chunks")
    check(lift0 is None and "steady approach" not in default and "steady approach: servo ratio" in quick,
          "the default lifts by its fixed distance and leaves the servo's ratio alone; pressSteadyTo sets it")
    press_force_n = s1 * 1e3 * math.pi * SPECIMEN_DIAMETER_M ** 2 / 4
    check(lift1 is not None and lift1[0] < lift1[1] and lift1[2] < 1e-3 * press_force_n,
          "pressLiftFree lifts the platen by less than the fixed distance, until it carries less than "
          "0.1 % of the press force")
for var, value, allowed in (("pressSteadyTo", "0.3", "must be 0 (off) or in [0.5, 0.95]"),
                            ("pressLiftFree", "2", "must be 0 (off) or 1")):
    rc, text = prepare("bad-" + var, ["-var", var, value])
    if not check(rc != 0 and f"{var} = {value}" in text and allowed in text and "platen force" not in text,
                 f"{var} = {value} stops with an error naming it and its range before the press"):
        print(text[-1500:])
finish()
