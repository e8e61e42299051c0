#!/usr/bin/python3
"""Tier 3: input/common/timestep.liggghts, the time step every clay deck takes
from its stiffest contact: dt = t_c/stepsPerContact with t_c = pi sqrt(m/(E pi r))
(two of the smallest spheres), the default N = 15, and an error naming
stepsPerContact below 5. Also: tillage_runner.py refuses a --pull-var that is
not NAME=VALUE before it runs anything.

usage: timestep_fragment.py build/liggghts-clay
"""
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
exe = sys.argv[1]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


deck = os.path.join(tempfile.mkdtemp(prefix="clay-dt-"), "dt.liggghts")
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
                    "--out", tempfile.mkdtemp(prefix="clay-pv-")], capture_output=True, text=True, errors="replace")
check(p.returncode != 0 and "--pull-var 'skin' is not NAME=VALUE" in p.stderr,
      f"a --pull-var without a value is refused: {p.stderr.strip()[-120:]!r}")
sys.exit(1 if failures else 0)
