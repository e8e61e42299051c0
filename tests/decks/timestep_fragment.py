#!/usr/bin/python3
"""Tier 3: input/common/timestep.liggghts, the time step every clay deck takes
from its stiffest contact: dt = t_c/stepsPerContact with t_c = pi sqrt(m/(E pi r))
(two of the smallest spheres), the default N = 15, and an error naming
stepsPerContact below 5. Also: tillage_runner.py refuses a --pull-var that is
not NAME=VALUE before it runs anything. And input/common/mass_scale.liggghts
(density scaling) stops with an error naming massScale outside [1, 100], as
the runner's --mass-scale does.

usage: timestep_fragment.py build/liggghts-clay
"""
import math
import os
import subprocess
import sys
from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
exe = sys.argv[1]


deck = os.path.join(work_dir("dt"), "dt.liggghts")
with open(deck, "w") as f:
    f.write("variable dtRadius equal 0.004\nvariable dtDensity equal 2566.67\nvariable dtYoungs equal 1.1982e8\n"
            "include input/common/timestep.liggghts\nprint \"RESULT ${dt} ${dtContactTime}\"\n")
m = 2566.67 * 4 / 3 * math.pi * 0.004 ** 3
tc = math.pi * math.sqrt(m / (1.1982e8 * math.pi * 0.004))
for extra, n in (([], 15), (["-var", "stepsPerContact", "10"], 10)):
    p = subprocess.run([exe, "-in", deck, "-log", "none", "-echo", "none"] + extra, cwd=ROOT,
                       capture_output=True, text=True, errors="replace")
    res = [l.split() for l in p.stdout.splitlines() if l.startswith("RESULT")]
    dt, got_tc = (float(x) for x in res[0][1:]) if res else (float("nan"), float("nan"))
    check(p.returncode == 0 and abs(got_tc / tc - 1) < 1e-9 and abs(dt / (tc / n) - 1) < 1e-9,
          f"stepsPerContact {n}: t_c {got_tc:.6g} s (expected {tc:.6g}), dt {dt:.6g} s = t_c/{n}")
p = subprocess.run([exe, "-in", deck, "-log", "none", "-echo", "none", "-var", "stepsPerContact", "3"], cwd=ROOT,
                   capture_output=True, text=True, errors="replace")
out = p.stdout + p.stderr
check(p.returncode != 0 and "stepsPerContact = 3" in out and ">= 5" in out,
      "stepsPerContact 3 stops with an error naming the variable and its range")
p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "tillage_runner.py"), "--pull-var", "skin",
                    "--out", work_dir("pv")], capture_output=True, text=True, errors="replace")
check(p.returncode == 2 and "--pull-var = 'skin': must be NAME=VALUE" in p.stderr and len(p.stderr.splitlines()) == 1,
      f"a --pull-var without a value is refused: {p.stderr.strip()[-120:]!r}")
# density scaling: a factor outside [1, 100] stops the deck (and the runner) with its name and range
ms = os.path.join(os.path.dirname(deck), "ms.liggghts")
with open(ms, "w") as f:
    f.write("atom_style granular\natom_modify map array sort 0 0\nregion box block 0 1 0 1 0 1 units box\n"
            "create_box 1 box\ncreate_atoms 1 single 0.5 0.5 0.5 units box\n"
            "set atom 1 diameter 0.1 density 2000\nvariable massScaleSet equal 1\n"
            "include input/common/mass_scale.liggghts\n")
for f_bad in ("0.5", "200"):
    p = subprocess.run([exe, "-in", ms, "-log", "none", "-echo", "none", "-var", "massScale", f_bad], cwd=ROOT,
                       capture_output=True, text=True, errors="replace")
    out = p.stdout + p.stderr
    check(p.returncode != 0 and f"massScale = {f_bad}" in out and "between 1 and 100" in out,
          f"massScale {f_bad} stops with an error naming the variable and its range")
p = subprocess.run([exe, "-in", ms, "-log", "none", "-echo", "none", "-var", "massScale", "4"], cwd=ROOT,
                   capture_output=True, text=True, errors="replace")
w = [l for l in p.stdout.splitlines() if l.startswith("density scaling:")]
# one sphere of 0.1 m at 2000 kg/m^3, densities x 4 and gravity / 4: weight m g
weight = 2000 * math.pi / 6 * 0.1 ** 3 * 9.81
got = float(w[0].split("weight ")[1].split()[0]) if w else float("nan")
check(p.returncode == 0 and abs(got / weight - 1) < 1e-9 and "gravity 2.4525 m/s^2" in (w[0] if w else ""),
      f"massScale 4: gravity 9.81/4, the weight stays m g = {weight:.6g} N ({got:.6g} N)")
p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "tillage_runner.py"), "--mass-scale", "0.5",
                    "--out", work_dir("ms")], capture_output=True, text=True, errors="replace")
check(p.returncode == 2 and "--mass-scale = 0.5: the density factor, -, must be in [1, 100]" in p.stderr,
      f"the runner refuses --mass-scale 0.5: {p.stderr.strip()[-120:]!r}")
finish()
