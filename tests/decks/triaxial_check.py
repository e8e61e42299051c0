#!/usr/bin/python3
"""Tier 3: the virtual triaxial test (input/triaxial/, postprocess/triaxial.py) on a coarse
specimen (r = 4 mm, side 20 r = 10 diameters, height one side, density scaling 25, 3 % of
axial strain): the bad inputs of the deck and of the script stop before any step with an error
naming them; unconfined and at 100 kPa on one rank, the servo walls hold sigma3, the deviator
rises from the start and is larger under confinement, the script's fit and files are there;
the 100 kPa test on 2 ranks gives the same peak within the spread of a granular test; undrained
at 100 kPa the volume is held and the analysis fits the total stresses; a servo that cannot
reach its stress in the chunks it is given stops the run.
usage: triaxial_check.py LIGGGHTS-CLAY"""
import json
import os
import subprocess
import sys

from clay_workflow.io.liggghts import ENV
from clay_workflow.io.paths import ROOT
from clay_workflow.lab.triaxial import read_curve, summarize
from clay_workflow.lab.triaxial_cell import analyse, parse, seed_primes
from clay_checks import check, finish, work_dir

exe = os.path.abspath(sys.argv[1])
soil = os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")
tmp = work_dir("triaxial")
COARSE = {"r": 0.004, "B": 0.08, "aspect": 1, "soil": soil, "strainEnd": 0.03, "massScale": 25}


def deck(variables, np=1):
    cmd = [exe, "-in", "input/triaxial/triaxial.liggghts", "-echo", "none", "-log", "none"]
    for k, v in variables.items():  # a list: an index variable of several values
        cmd += ["-var", k] + ([str(x) for x in v] if isinstance(v, list) else [str(v)])
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    return subprocess.run(cmd, cwd=ROOT, env=ENV, capture_output=True, text=True, errors="replace")


def refused(p, name):
    err = [line for line in (p.stdout + p.stderr).splitlines() if "ERROR" in line]
    return p.returncode != 0 and err and name in err[0] and "Step" not in p.stdout, err


# the deck's bad input, before any step
both = os.path.join(tmp, "both.liggghts")
with open(both, "w") as f:
    f.write("unfix clay_clayBrittleBond\nfix b1 all property/global clayBrittleBond peratomtypepair 3 1 1 1 1 1 1 1 1 1\n"
            "fix b2 all property/global clayBondShearRatio peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5\n")
for what, var, name in (("sigma3 < 0", {"sigma3": -1}, "sigma3"),
                        ("a specimen narrower than 10 diameters", {"B": 0.05}, "B = 0.05"),
                        ("a strain rate <= 0", {"strainRate": -1}, "strainRate"),
                        ("an aspect outside [1, 3]", {"aspect": 0.5}, "aspect"),
                        ("undrained neither 0 nor 1", {"undrained": 2}, "undrained = 2"),
                        ("undrained without a cell pressure", {"undrained": 1, "sigma3": 0}, "undrained = 1 needs"),
                        ("a volume loop gain out of range", {"volumeLoopGain": 0.5}, "volumeLoopGain"),
                        ("a bond shear strength with brittle bonds", {"params": both}, "clayBondShearRatio"),
                        ("compactionDensityInCore neither 0 nor 1", {"compactionDensityInCore": 2},
                         "compactionDensityInCore = 2")):
    p = deck(dict(COARSE, out=tmp, **var))
    ok, err = refused(p, name)
    check(ok, f"deck: {what} stops with an error naming it: {err[0] if err else (p.stdout + p.stderr)[-300:]!r}")

# the script's bad input: one line, exit status 2, no traceback, nothing run
script = [sys.executable, os.path.join(ROOT, "postprocess", "triaxial.py")]
for args, name in ((["--sigma3", "-25e3", "50e3"], "--sigma3 = -25000"), (["--sigma3", "50e3"], "--sigma3"),
                   (["--side", "0.05"], "--side = 0.05"), (["--strain-end", "0"], "--strain-end"),
                   (["--radius", "x"], "--radius"), (["--drainage", "wet"], "--drainage"),
                   (["--volume-loop-gain", "0"], "--volume-loop-gain = 0")):
    base = {"--soil": soil, "--radius": "0.004", "--out": os.path.join(tmp, "never"), "--exe": exe}
    argv = [x for k, v in base.items() if k not in args for x in (k, v)] + args
    p = subprocess.run(script + argv, cwd=ROOT, env=ENV, capture_output=True, text=True)
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 2 and len(lines) == 1 and name in lines[0] and "Traceback" not in p.stderr
          and not os.path.exists(os.path.join(tmp, "never", "specimen")),
          f"script: {' '.join(args)} is one line naming it, exit 2: {p.stderr.strip()!r}")

# unconfined and at 100 kPa on one rank, through the script
out = os.path.join(tmp, "fit")
p = subprocess.run(script + ["--soil", soil, "--radius", "0.004", "--side", "0.08", "--aspect", "1",
                             "--sigma3", "0", "100e3", "--strain-end", "0.03", "--mass-scale", "25",
                             "--jobs", "2", "--out", out, "--exe", exe],
                   cwd=ROOT, env=ENV, capture_output=True, text=True)
print(p.stdout[-1500:], p.stderr[-2000:])
check(p.returncode == 0, "postprocess/triaxial.py runs the coarse specimen unconfined and at 100 kPa")
if p.returncode == 0:
    runs = {}
    for s3 in (0, 100):
        d = read_curve(os.path.join(out, f"sigma3_{s3:g}"))
        runs[s3] = summarize(d)
        q = d["deviator_kPa"]
        check(q[len(q) // 3] > max(q[0], 0.0) and max(q) > 20,
              f"{s3} kPa: the deviator rises from the start (to {max(q):.0f} kPa)")
        if s3:
            lateral = [0.5 * (a + b) for a, b in zip(d["sigma_x_kPa"], d["sigma_y_kPa"])]
            # the walls lag while the specimen dilates, in proportion to the strain per step (docs/
            # triaxial.md): 2.7 % on average and 12.6 % at worst measured here at density scaling 25
            worst = max(abs(x / s3 - 1) for x in lateral)
            mean = runs[s3]["sigma3_deviation"]
            check(mean < 0.05 and worst < 0.15,
                  f"100 kPa: the servo walls hold sigma3, {100 * mean:.1f} % off on average (< 5 %), "
                  f"{100 * worst:.1f} % at worst (< 15 %) at density scaling 25")
    check(runs[100]["peak_deviator_kPa"] > runs[0]["peak_deviator_kPa"],
          f"confinement raises the strength ({runs[0]['peak_deviator_kPa']:.0f} and "
          f"{runs[100]['peak_deviator_kPa']:.0f} kPa)")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(all(k in summary["fit"] for k in ("c_kPa", "phi_deg", "c_se_kPa", "phi_se_deg"))
          and summary["ucs_peak_kPa"] == runs[0]["peak_deviator_kPa"],
          f"summary.json: c = {summary['fit']['c_kPa']:.0f} kPa, phi = {summary['fit']['phi_deg']:.1f} deg, "
          f"the UCS peak {summary['ucs_peak_kPa']:.0f} kPa")
    # one confined circle: no confined envelope, so no Mohr-Coulomb check of it (not a number)
    check(summary["fit_confined"] is None and summary["mohr_coulomb_confined_over_ucs"] is None
          and abs(summary["mohr_coulomb_over_ucs"] * summary["ucs_peak_kPa"] - summary["mohr_coulomb_ucs_kPa"]) < 1e-6,
          "summary.json: the all-circle check as the ratio, none from one confined circle")
    check(os.path.getsize(os.path.join(out, "triaxial.png")) > 10000, "triaxial.png drawn")
    check(len(open(os.path.join(out, "triaxial.csv")).read().splitlines()) == 3, "triaxial.csv: a row per test")
    spec = os.path.join(out, "specimen", "specimen.restart")
    # 100 kPa on 2 ranks from the same specimen
    two = os.path.join(tmp, "two")
    os.makedirs(two)
    p2 = deck(dict(COARSE, sigma3=100e3, out=two, prepare=0, specimen=spec, cell=os.path.join(out, "cell.liggghts")),
              np=2)
    check(p2.returncode == 0 and "triaxial: done" in p2.stdout, "100 kPa on 2 ranks runs" + (
        "" if p2.returncode == 0 else f": {(p2.stdout + p2.stderr)[-600:]}"))
    if p2.returncode == 0:
        peak2 = summarize(read_curve(two))["peak_deviator_kPa"]
        peak1 = runs[100]["peak_deviator_kPa"]
        check(abs(peak2 / peak1 - 1) < 0.15,
              f"2 ranks: the same peak within 15 % ({peak2:.0f} against {peak1:.0f} kPa on one rank)")
    # undrained at 100 kPa from the same specimen: the side walls hold the cell's volume, the
    # lateral (effective) stress moves off sigma3, and the analysis fits the total stresses
    undrained = os.path.join(tmp, "undrained")
    os.makedirs(undrained)
    p5 = deck(dict(COARSE, sigma3=100e3, undrained=1, out=undrained, prepare=0, specimen=spec,
                   cell=os.path.join(out, "cell.liggghts")))
    check(p5.returncode == 0 and "the side walls hold the volume" in p5.stdout, "undrained at 100 kPa runs" + (
        "" if p5.returncode == 0 else f": {(p5.stdout + p5.stderr)[-600:]}"))
    if p5.returncode == 0:
        d = read_curve(undrained)
        ev = d["volumetric_strain"]
        lateral = [0.5 * (a + b) for a, b in zip(d["sigma_x_kPa"], d["sigma_y_kPa"])]
        drained_ev = runs[100]["volumetric_strain_end"]
        # the loop's lag, the strain per step / volumeLoopGain, is 4.7e-4 at density scaling 25
        check(max(abs(x) for x in ev) < 1e-3 and abs(drained_ev) > 5 * max(abs(x) for x in ev),
              f"undrained: the volume held within {max(abs(x) for x in ev):.1e} (drained: {drained_ev:.1e} at the end)")
        check(max(abs(x / 100 - 1) for x in lateral) > 0.2,
              f"undrained: the effective lateral stress moves off sigma3 (from {min(lateral):.0f} to {max(lateral):.0f} kPa)")
        a = parse(["--soil", soil, "--radius", "0.004", "--sigma3", "0", "100e3", "--drainage", "undrained",
                   "--out", undrained, "--exe", exe])
        s = analyse(a, [os.path.join(out, "sigma3_0"), undrained])
        r = s["runs"][1]
        check(s["drainage"] == "undrained" and r["sigma3_at_peak_kPa"] == 100
              and abs(r["sigma1_at_peak_kPa"] - 100 - r["peak_deviator_kPa"]) < 1e-9
              and abs(r["pore_pressure_at_peak_kPa"] - (100 - r["sigma3_effective_at_peak_kPa"])) < 1e-9
              and s["fit_effective"] is not None and s["fit_effective"]["phi_deg"] != s["fit"]["phi_deg"],
              f"undrained analysis: total-stress circles on the cell pressure (phi {s['fit']['phi_deg']:.1f} deg), "
              f"the effective ones beside them (phi' {s['fit_effective']['phi_deg']:.1f} deg), "
              f"pore pressure {r['pore_pressure_at_peak_kPa']:.0f} kPa at the peak")
    # another packing of the same preparation (triaxial.py --seed 1): the pours' seeds on the
    # command line replace the deck's list, the specimen reaches the same density another way
    other = os.path.join(tmp, "seed1")
    os.makedirs(other)
    p4 = deck(dict(COARSE, out=other, test=0, seed=seed_primes(1)))
    words0 = open(os.path.join(out, "specimen", "packing.txt")).read().split()
    words1 = open(os.path.join(other, "packing.txt")).read().split() if p4.returncode == 0 else []
    por = [float(w[w.index("porosity") + 1]) for w in (words0, words1) if "porosity" in w]
    check(p4.returncode == 0 and "51000041" in open(os.path.join(other, "log.lammps")).read() and len(por) == 2
          and por[0] != por[1] and abs(por[1] - por[0]) < 0.02,
          f"--seed 1: another packing ({por}) of the same preparation, its seeds in the log")
    # the density criterion in the specimen's core (compactionDensityInCore 1): the press stops
    # when the core, not the mould, holds the state's 1.40 g/cm^3, at a lower stress; measured
    # after the release the core stands within 3 % of the state, where the mould's criterion
    # leaves it denser than the state
    core = os.path.join(tmp, "core")
    os.makedirs(core)
    p6 = deck(dict(COARSE, out=core, test=0, compactionDensityInCore=1))
    def packed(folder):
        w = open(os.path.join(folder, "packing.txt")).read().split()
        return float(w[w.index("bulk_density_dry_g_cm3") + 1]), float(w[w.index("compaction_stress_Pa") + 1])
    mould_density, mould_stress = packed(os.path.join(out, "specimen"))
    core_density, core_stress = packed(core) if p6.returncode == 0 else (0.0, 0.0)
    check(p6.returncode == 0 and "the density criterion measures the core" in p6.stdout
          and abs(core_density / 1.40 - 1) < 0.03 and mould_density > 1.02 * 1.40
          and core_stress < 0.7 * mould_stress,
          f"compactionDensityInCore 1: the core at {core_density:.3f} g/cm^3 (state 1.40) pressed to "
          f"{core_stress / 1e3:.0f} kPa; the mould's criterion {mould_density:.3f} at {mould_stress / 1e3:.0f} kPa")
    # a servo that cannot reach its stress in the chunks it has
    stuck = os.path.join(tmp, "stuck")
    os.makedirs(stuck)
    p3 = deck(dict(COARSE, sigma3=50e3, out=stuck, prepare=0, specimen=spec, nconsolidateMax=1, servoTolerance=0.0001))
    err = [line for line in (p3.stdout + p3.stderr).splitlines() if "ERROR" in line]
    check(p3.returncode != 0 and err and "did not reach the confining stress" in err[0],
          f"a servo short of sigma3 stops the run: {err[0] if err else (p3.stdout + p3.stderr)[-300:]!r}")
sys.exit(finish())
