"""Workflow: scripts/fullscale-study.sh on a machine that starts anew, with every case already
published. The published folder is a copy of the committed targeted experiments
(docs/results/full-scale/experiments: their bins' fragment stamps are checked against the
fragments the runner writes now) and made-up finished study cases (tests/support/
synthetic_cases.py) with their bins' info. The script must restore all of them, pull nothing
(its executable is /bin/false), publish the report of the eleven cases, and stop early where
OUT/STOP says so."""
import argparse
import hashlib
import json
import os
import shutil
import subprocess

import numpy as np

from clay_checks import check, finish, work_dir
from clay_workflow.study import experiments as ex
from clay_workflow.io.paths import ROOT
from clay_workflow.study.matrix import bin_dir, case_name, parse_cases
from synthetic_cases import write_case

work = work_dir("fullscale-study")
published = os.path.join(work, "published")
shutil.copytree(os.path.join(ROOT, "docs", "results", "full-scale", "experiments"),
                os.path.join(published, "experiments"))
rng = np.random.default_rng(3)
cases = parse_cases("all")
for tool, soil, seed in cases:
    folder = write_case(published, case_name(argparse.Namespace(seed=0), tool, soil, seed),
                        10000.0 + 1000 * seed, 0.2, rng)
    os.remove(os.path.join(folder, "done"))  # publish.py copies no marker
    open(os.path.join(folder, "paraview.png"), "w").close()
    summary = json.load(open(os.path.join(folder, "summary.json")))
    summary.update(scale=1.0, travel_m=0.5, mass_scale=9.0)
    json.dump(summary, open(os.path.join(folder, "summary.json"), "w"))
    b = bin_dir(published, soil, 1.0, seed=seed)
    open(os.path.join(folder, "bin.txt"), "w").write(f"/lost/machine/out/bins/{os.path.basename(b)}\n")
    os.makedirs(b, exist_ok=True)
    fragment = os.path.join(ROOT, "input", "soils", "calibrated", f"{soil}.liggghts")
    open(os.path.join(b, "fragment.sha256"), "w").write(
        f"{hashlib.sha256(open(fragment, 'rb').read()).hexdigest()}  {fragment}\n")
    open(os.path.join(b, "soilbin_info.liggghts"), "w").write(
        f"variable binScale equal 1.0\nvariable soilSurface equal 0.288\nvariable binParticles equal 40670\n"
        f"variable binSeed equal {seed}\n")

env = dict(os.environ, EXE="/bin/false")


def study(out):
    return subprocess.run(["sh", os.path.join(ROOT, "scripts", "fullscale-study.sh"), out, published],
                          capture_output=True, text=True, env=env)


# paused: OUT/STOP before the start stops it after the first case of the first bin
paused = os.path.join(work, "paused")
os.makedirs(paused)
open(os.path.join(paused, "STOP"), "w").close()
r = study(paused)
check(r.returncode == 0 and "=== paused after cultivator:hard-dry:0 (finished)" in r.stdout
      and len(os.listdir(os.path.join(paused, "cases"))) == 1,
      "OUT/STOP pauses the study after the case under way, with status 0") or print(r.stdout, r.stderr)
check("cultivator-hard-dry" in open(os.path.join(published, "report.md")).read(),
      "a case that finished before the pause is published")

out = os.path.join(work, "out")
r = study(out)
check(r.returncode == 0 and "=== study done" in r.stdout, "the study runs to its end") or print(r.stdout, r.stderr)
names = sorted(os.listdir(os.path.join(out, "cases"))) if os.path.isdir(os.path.join(out, "cases")) else []
check(len(names) == len(cases) == 11 and all(os.path.exists(os.path.join(out, "cases", n, "restored.txt")) for n in names),
      "all eleven published cases (the matrix and the spread cases in two more seeds) are restored")
check(not any(os.path.exists(os.path.join(out, "cases", n, "screen.txt")) for n in names)
      and not os.path.isdir(os.path.join(out, "bins")) and not os.path.isdir(os.path.join(out, "experiments", "baseline", "bins")),
      "nothing is pulled and no bin is built when everything is published")
restored_experiments = sum(len(os.listdir(os.path.join(out, "experiments", v, "cases")))
                           for v in os.listdir(os.path.join(out, "experiments")))
planned = sum(len(c) for c in ex.plan(ex.EXPERIMENTS, 0).values())
check(restored_experiments == planned == 23,
      f"the targeted experiments' {planned} cases are restored too ({restored_experiments})")
report = open(os.path.join(published, "report.md")).read()
check(all(f"| {n} |" in report for n in names) and f"and {planned} of the targeted experiments' cases" in report,
      "the published report has every case and names the restored ones")
records = [open(os.path.join(published, "cases", n, "bin.txt")).read() for n in names]
check(all(t.startswith("bins/") and t.count("/") == 1 for t in records),
      "the published cases name their bin by its published folder, with no machine's path "
      f"({sorted(set(records))[:2]})")
check(r.stdout.index("=== cultivator:hard-dry:0") < r.stdout.index("=== knife:hard-dry:1")
      < r.stdout.index("=== combined:hardpan:0"), "the cases run bin by bin, the fullest bin first")
finish()
