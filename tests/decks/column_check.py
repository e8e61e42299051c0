#!/usr/bin/python3
"""Tier 3: the demo deck (input/demo/column.liggghts), shortened, on 1 and 2
MPI ranks. A cohesive column must stand (centre of mass above 90 % of its
height, under 10 % of the particles outside the mould) on both rank counts,
the two must agree within 3 %, and the cohesionless column must slump. The two single-rank
runs (cohesive and cohesionless) go side by side, the 2-rank run after them: the test holds
2 cores (tests/CMakeLists.txt), and one single-rank run at a time left one idle.

usage: column_check.py path/to/liggghts-clay
"""
import os
import re
import subprocess
import sys
from clay_checks import check, finish, work_dir
from clay_workflow.io.liggghts import ENV

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXE = os.path.abspath(sys.argv[1])


def start(np, cohesive):
    """Starts the column deck on np ranks; its result comes from result()."""
    out = work_dir("column")
    cmd = [EXE, "-in", "input/demo/column.liggghts", "-var", "cohesive", str(cohesive), "-var", "out", out,
           "-var", "tstand", "0.06", "-log", "none", "-echo", "none"]
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    # the screen output goes to a file: two runs side by side must not wait on a full pipe
    screen = os.path.join(out, "screen.txt")
    with open(screen, "w") as f:
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=f, stderr=subprocess.STDOUT, env=ENV)
    return np, cohesive, p, screen


def result(run):
    """The centre of mass's height after over before, and the fraction outside the mould."""
    np, cohesive, p, screen = run
    p.wait(timeout=900)
    stdout = open(screen, errors="replace").read()
    m = re.search(r"RESULT cohesive \d com_height_before (\S+) com_height_after (\S+) "
                  r"fraction_outside (\S+)", stdout)
    if p.returncode != 0 or not m:
        print(stdout[-4000:])
        sys.exit(f"column deck failed on {np} rank(s), cohesive {cohesive}")
    ratio = float(m.group(2)) / float(m.group(1))
    print(f"{np} rank(s), cohesive {cohesive}: centre of mass {ratio:.3f} of initial, "
          f"{float(m.group(3)):.1%} outside the mould")
    return ratio, float(m.group(3))


serial = [start(1, 1), start(1, 0)]
(r1, f1), (r0, f0) = [result(r) for r in serial]
r2, f2 = result(start(2, 1))
for n, r, f in ((1, r1, f1), (2, r2, f2)):
    check(r > 0.9 and f < 0.1, f"the cohesive column stands on {n} rank(s)")
check(abs(r1 - r2) < 0.03 and abs(f1 - f2) < 0.03, "1 and 2 ranks agree")
check(r0 < 0.85 and f0 > 0.1, "the cohesionless column slumps")
finish()
