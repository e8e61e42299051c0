#!/usr/bin/python3
"""Tier 3: the unconfined compression deck as a user runs it first, preparing
and compressing in one LIGGGHTS process (input/ucs/ucs.liggghts with its
defaults), on a coarse specimen (4 mm spheres) to 1 % strain: it finishes and
the platen carries load; and the same with the bonds of the test as the preparation left
them (clayTestBondGrowth 0). (The calibration compresses from a restart, a
different path through the decks: a thermo_style left by the preparation once
broke this one.)

usage: ucs_one_run.py build/liggghts-clay
"""
import csv
import os
import subprocess
import sys

from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

def run(name, extra=()):
    out = work_dir(name)
    p = subprocess.run([sys.argv[1], "-in", "input/ucs/ucs.liggghts", "-var", "r", "0.004", "-var", "out", out,
                        "-var", "strainEnd", "0.01", "-echo", "none", "-log", "none"] + list(extra),
                       cwd=ROOT, capture_output=True, text=True, errors="replace")
    rows = []
    if os.path.exists(os.path.join(out, "ucs_raw.csv")):
        rows = list(csv.DictReader(open(os.path.join(out, "ucs_raw.csv"))))
    return p, rows, max((float(r["axial_stress_kPa"]) for r in rows), default=0.0)


p, rows, peak = run("ucs1")
ok = p.returncode == 0 and "UCS: done" in p.stdout and len(rows) > 10 and peak > 1.0
if not check(ok, f"prepare and compress in one run: exit {p.returncode}, "
             f"{len(rows)} rows, highest stress {peak:.1f} kPa"):
    print((p.stdout + p.stderr)[-2000:])
# the compression with the bonds as the preparation left them (input/common/test_bonds.liggghts):
# the preparation is the same, the test says so and runs
p, rows, peak = run("ucs1-undrained", ["-var", "clayTestBondGrowth", "0"])
ok = (p.returncode == 0 and "UCS: done" in p.stdout and len(rows) > 10 and peak > 1.0
      and "bonds in this test: as the preparation left them" in p.stdout)
if not check(ok, f"the same with clayTestBondGrowth 0: exit {p.returncode}, {len(rows)} rows, "
             f"highest stress {peak:.1f} kPa"):
    print((p.stdout + p.stderr)[-2000:])
finish()
