#!/usr/bin/python3
"""Identifiability of the calibration, small and quick: a large
radius and a short strain range. Makes a "measured" curve by running the
virtual test with known parameters (a specimen prepared with them and
compressed, as every candidate is), starts postprocess/calibrate.py away from
them, and requires it to recover them within TOLERANCE (relative); the
calibrated fragment carries the compaction stress of the best candidate's own
specimen.

usage: calibration_identifiability.py path/to/liggghts-clay
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from clay_workflow.lab import calibration as calibrate
from clay_workflow.io.deck_io import read_fragment
from clay_workflow.lab.ucs import read_curve

# clayCohesionK3 sets the bond strength and so the curve; the elastic limit
# hardly shows in a 1.5 % curve of so coarse a specimen (a two-parameter run
# recovered k3 within 2 % but the elastic limit 73 % off at a misfit of 4e-4:
# not identifiable here, docs/unconfined-compression.md), so it is not fitted.
TRUTH = {"clayCohesionK3": 0.0015}
RANGES = {"clayCohesionK3": "0.0008:0.008:log"}
START = {"clayCohesionK3": 0.005}
# The objective of so coarse a specimen (about 1,000 spheres) is noisy: a bonded packing fails
# along another path when k3 moves a little, and which path depends on the specimen's
# microstructure. Measured on one specimen: misfits 0.0024-0.0094 all over k3 = 0.0011-0.0017
# (the truth 0.0015), against 0.13-0.24 outside that basin (0.0008, 0.0019-0.005); on another
# specimen (the preparation moved at round-off) the same search had recovered k3 within 10 %.
# So the test asks for the basin: k3 within 25 % and a misfit well inside it.
TOLERANCE = 0.25
BASIN_MISFIT = 0.02
# Five rounds of four (calibrate.py's default is six): the suite's largest cost (half its CPU
# time). On this search the basin was first reached in round 4 (k3 0.001643, misfit 0.0074);
# rounds 5 and 6 found nothing better. A round's candidates depend on the rounds before it
# only, so five rounds take the same path.
ROUNDS = 5
COMMON = ["--radius", "0.004", "--dstrain", "0.0005", "--soil",
          os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")]


def main():
    exe = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="clay-identifiability-")
    run_dir = os.path.join(work, "calibration")
    # 1. the "measured" curve: the truth, prepared and compressed as a candidate is
    args = argparse.Namespace(run_dir=os.path.join(work, "truth"), exe=exe, soil=COMMON[5], radius=0.004,
                              strain_end=0.015, dstrain=0.0005, vplaten=1 / 60, specimen_height=None)
    params = [calibrate.Param(f"{k}={v}") for k, v in RANGES.items()]
    runner = calibrate.Runner(args, params)
    truth_dir, variables = runner.prepare_candidate(TRUTH)
    runner.liggghts(truth_dir, variables)
    strain, stress = read_curve(truth_dir)
    exp = os.path.join(work, "measured.csv")
    with open(exp, "w") as f:
        f.write("axial_strain,axial_stress_kPa\n")
        for e, s in zip(strain, stress):
            f.write(f"{e:.8g},{s:.8g}\n")
    print(f"measured curve: {len(strain)} points, peak {max(stress):.1f} kPa")
    # 2. calibrate from a start away from the truth
    cmd = [sys.executable, os.path.join(ROOT, "postprocess", "calibrate.py"), "--experiment", exp,
           "--run-dir", run_dir, "--exe", exe, "--rounds", str(ROUNDS), "--batch", "4", "--jobs", "2"] + COMMON
    for k, v in RANGES.items():
        cmd += ["--param", f"{k}={v}", "--start", f"{k}={START[k]}"]
    subprocess.run(cmd, check=True)
    result = json.load(open(os.path.join(run_dir, "best.json")))
    best = result["params"]
    ok = result["objective"] < BASIN_MISFIT
    print(f"best misfit {result['objective']:.4g} (inside the basin: < {BASIN_MISFIT})")
    for k, v in TRUTH.items():
        err = abs(best[k] / v - 1)
        print(f"{k}: true {v:g}, recovered {best[k]:.4g}, error {err:.1%} (tolerance {TOLERANCE:.0%})")
        ok = ok and err <= TOLERANCE
    # the calibrated fragment: the soil's, the stress the best candidate's own specimen reached
    # its density at, the fit
    cal, cal_props = read_fragment(os.path.join(run_dir, "calibrated.liggghts"))
    best_dir = os.path.join(run_dir, "runs", calibrate.candidate_key(best))
    words = open(os.path.join(best_dir, "packing.txt")).read().split()
    stress = float(words[words.index("compaction_stress_Pa") + 1])
    same = abs(cal["clayCompactionStressUpper"] / stress - 1) < 1e-9 and \
        abs(cal_props["clayCohesionK3"][0][0] / best["clayCohesionK3"] - 1) < 1e-6
    print(f"calibrated.liggghts: compaction stress {cal['clayCompactionStressUpper'] / 1e3:.1f} kPa "
          f"(the specimen's {stress / 1e3:.1f} kPa), k3 {cal_props['clayCohesionK3'][0][0]:.4g}: "
          + ("ok" if same else "FAIL"))
    ok = ok and same
    # 3. resuming does not redo finished runs
    before = len(os.listdir(os.path.join(run_dir, "runs")))
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    after = len(os.listdir(os.path.join(run_dir, "runs")))
    same = json.load(open(os.path.join(run_dir, "best.json")))["params"] == best
    print(f"resume: {before} run folders before, {after} after, same best: {same}")
    ok = ok and before == after and same
    if ok:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print("kept", work)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
