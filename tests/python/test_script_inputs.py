#!/usr/bin/python3
"""The long-run scripts that take their settings from the environment (the calibration in shear
of a soil state, the speed study, the bin levers, the contact cost, the host's ceiling for two ranks, the full-scale study) refuse a bad setting the way the entry points do, before they
run anything: exit status 2, one line on stderr that names the script, the setting and its
value, and no output folder made.

usage: test_script_inputs.py LIGGGHTS_CLAY
"""
import json
import os
import subprocess
import sys

from clay_checks import check, finish, work_dir

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def main():
    exe = sys.argv[1]
    work = work_dir("scripts")
    out = os.path.join(work, "never-made")
    calibrate = os.path.join(ROOT, "scripts", "calibrate-in-shear.sh")
    speed = os.path.join(ROOT, "bench", "speed_study.sh")
    levers = os.path.join(ROOT, "bench", "bin_levers.sh")
    study = os.path.join(ROOT, "scripts", "fullscale-study.sh")
    ceiling = os.path.join(ROOT, "bench", "core_ceiling.sh")
    cost = os.path.join(ROOT, "bench", "contact_cost.sh")
    build = os.path.dirname(exe)
    packing_txt = os.path.join(work, "packing.txt")  # a specimen's, pressed too loose for a calibration
    with open(packing_txt, "w") as f:
        f.write("triaxial-specimen porosity 0.75 bulk_density_wet_g_cm3 0.9 bulk_density_dry_g_cm3 0.8\n")
    # (script, arguments, environment, the words the one line must hold)
    cases = [
        (calibrate, ["mud", out], {}, ["STATE = mud"]),
        (calibrate, ["hard-dry", out], {"EXE": "/nonexistent"}, ["EXE = /nonexistent"]),
        (calibrate, ["soft-wet", out], {}, ["STATE = soft-wet", "K3_START"]),
        (calibrate, ["soft-wet", out], {"K3_START": "-0.005"}, ["K3_START = -0.005", "> 0"]),
        (calibrate, ["soft-wet", out], {"K3_START": "abc"}, ["K3_START = abc"]),
        (calibrate, ["hard-dry", out], {"K3_FACTOR": "0"}, ["K3_FACTOR = 0", "> 0"]),
        (calibrate, ["hard-dry", out], {"K3_RANGE": "2:3"}, ["K3_RANGE = 2:3", "LOW <= 1 <= HIGH"]),
        (calibrate, ["hard-dry", out], {"K3_RANGE": "0.5"}, ["K3_RANGE = 0.5"]),
        (calibrate, ["hard-dry", out], {"OPTIONS": "/nonexistent.liggghts"}, ["OPTIONS = /nonexistent.liggghts"]),
        (calibrate, ["hard-dry", out], {"DRAINAGE": "wet"}, ["DRAINAGE = wet", "drained or undrained"]),
        (calibrate, ["hard-dry", out], {"DENSITY_IN": "cellar"}, ["DENSITY_IN = cellar", "mould or core"]),
        (calibrate, ["hard-dry", out], {"PHI_WEIGHT": "-1"}, ["PHI_WEIGHT = -1", ">= 0"]),
        (calibrate, ["hard-dry", out], {"EXTRA_PARAMS": "clayBogus=1:2"}, ["EXTRA_PARAMS: clayBogus=1:2", "peratomtypepair"]),
        (calibrate, ["hard-dry", out], {"EXTRA_PARAMS": "clayBondTensileStrength=2e5"}, ["clayBondTensileStrength=2e5", "LO:HI"]),
        (calibrate, ["hard-dry", out], {"EXTRA_PARAMS": "clayBondTensileStrength=2e5:2e6:log",
                                        "EXTRA_STARTS": "clayElasticLimit=0.01"}, ["EXTRA_STARTS: clayElasticLimit=0.01"]),
        (calibrate, ["hard-dry", out], {"PARAMS": "clayBondTensileStrength=5e5:2e6:log", "RS_START": "1"},
         ["RS_START = 1", "not used with PARAMS"]),
        (calibrate, ["hard-dry", out], {"PARAMS": "clayBondTensileStrength=5e5"}, ["PARAMS", "LO:HI"]),
        # the state fragment's peratomtype property is not a pair parameter a search may move
        (calibrate, ["hard-dry", out], {"PARAMS": "youngsModulus=1e7:1e8:log"}, ["youngsModulus=1e7:1e8:log", "peratomtypepair"]),
        (calibrate, ["hard-dry", out], {"PACKING_POROSITY": "0.7"}, ["PACKING_POROSITY = 0.7", "[0.2, 0.6]"]),
        (calibrate, ["hard-dry", out], {"PACKING_POROSITY": os.path.join(ROOT, "README.md")},
         ["PACKING_POROSITY = " + os.path.join(ROOT, "README.md"), "names no porosity"]),
        (calibrate, ["hard-dry", out], {"PACKING_POROSITY": packing_txt}, ["PACKING_POROSITY = " + packing_txt, "[0.2, 0.6], it is 0.75"]),
        (calibrate, ["hard-dry", out], {"COMPACTION_STRESS": "-4e5"}, ["COMPACTION_STRESS = -4e5", "> 0"]),
        (calibrate, ["hard-dry", out], {"PEAK_WINDOW": "0.05"}, ["PEAK_WINDOW = 0.05", "[0, 0.03]"]),
        (speed, [out], {"SOILS": "/nonexistent"}, ["SOILS = /nonexistent", "no such folder"]),
        (levers, [out], {"SOIL": "/nonexistent.liggghts"}, ["SOIL = /nonexistent.liggghts", "no such file"]),
        (levers, [out], {"SEEDS": "0 x"}, ["SEEDS = 0 x", "whole numbers"]),
        (levers, [out], {"VARIANTS": "steady"}, ["VARIANTS: steady", "NAME:VAR=VALUE"]),
        (levers, [out], {"VARIANTS": "steady:pressSteadyTo"}, ["VARIANTS: steady:pressSteadyTo", "VAR=VALUE"]),
        (ceiling, ["/nonexistent"], {}, ["build-dir = /nonexistent", "liggghts-clay"]),
        (ceiling, [build], {"REPEAT": "0"}, ["REPEAT = 0", "whole number >= 1"]),
        (ceiling, [build], {"MODELS": "clay hooke"}, ["MODELS: hooke", "spring"]),
        (cost, [build], {"BEFORE": "/nonexistent"}, ["BEFORE = /nonexistent", "liggghts-clay"]),
        (cost, [build], {"N": "3.5"}, ["N = 3.5", "whole number >= 1"]),
        (study, [out], {"COMPARE_WITH": "/nonexistent"}, ["COMPARE_WITH = /nonexistent", "no such folder"]),
    ]
    for script, argv, env, words in cases:
        e = dict(os.environ, EXE=exe)
        e.update(env)
        p = subprocess.run(["sh", script] + argv, capture_output=True, text=True, cwd=ROOT, env=e, timeout=60)
        lines = p.stderr.strip().splitlines()
        name = os.path.basename(script)
        ok = (p.returncode == 2 and len(lines) == 1 and lines[0].startswith(name)
              and all(w in lines[0] for w in words) and not os.path.exists(out))
        setting = " ".join(f"{k}={v}" for k, v in env.items())
        check(ok, f"{setting} {name} {' '.join(argv[:1])}: exit {p.returncode}, {lines[-1] if lines else ''!r}")
    # a setting the calibration itself checks (calibrate_joint.py --check, run before OUT is made):
    # its one line is the tool's and names the tool's option
    e = dict(os.environ, EXE=exe, BUDGET="1")
    p = subprocess.run(["sh", calibrate, "hard-dry", out], capture_output=True, text=True, cwd=ROOT, env=e, timeout=120)
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 2 and len(lines) == 1 and lines[0].startswith("calibrate_joint: --budget = 1")
          and not os.path.exists(out), f"BUDGET=1 calibrate-in-shear.sh: exit {p.returncode}, {lines[-1] if lines else ''!r}")
    # the check runs nothing: with every setting good, the calibration that runs is the one on the
    # state's fragment re-written for PACKING_POROSITY (an engine that fails at once stops it at
    # its first candidate; the run folder's inputs.json names the soil it ran on)
    fake = os.path.join(work, "fake-build")
    os.makedirs(fake)
    os.symlink(os.path.abspath(os.path.join(build, "clay-soil")), os.path.join(fake, "clay-soil"))
    with open(os.path.join(fake, "liggghts-clay"), "w") as f:
        f.write("#!/bin/sh\nexit 1\n")
    os.chmod(os.path.join(fake, "liggghts-clay"), 0o755)
    ran = os.path.join(work, "ran")
    # (the porosity read off a specimen's packing.txt)
    specimen_txt = os.path.join(work, "specimen-packing.txt")
    with open(specimen_txt, "w") as f:
        f.write("triaxial-specimen porosity 0.489 bulk_density_wet_g_cm3 1.52 bulk_density_dry_g_cm3 1.38\n")
    e = dict(os.environ, EXE=os.path.join(fake, "liggghts-clay"), PACKING_POROSITY=specimen_txt,
             PARAMS="clayBondTensileStrength=8e5:2e6:log coefficientFriction=0.01:0.15", BUDGET="4")
    p = subprocess.run(["sh", calibrate, "hard-dry", ran], capture_output=True, text=True, cwd=ROOT, env=e, timeout=300)
    inputs = os.path.join(ran, "joint", "inputs.json")
    soil = json.load(open(inputs)).get("soil") if os.path.exists(inputs) else None
    rewritten = os.path.join(ran, "hard-dry.liggghts")
    porosity_line = "variable clayPackingPorosity equal 0.489"
    check(p.returncode != 0 and soil == rewritten and os.path.exists(rewritten)
          and porosity_line in open(rewritten).read(),
          f"PACKING_POROSITY=packing.txt (0.489): the calibration runs on the re-written fragment (it ran on {soil})")
    # the state fragment's own pair property (the soil's mu) passes the script's check and
    # reaches the calibration's: its budget line counts it among the free parameters
    e = dict(os.environ, EXE=exe, BUDGET="1", PARAMS="coefficientFriction=0.01:0.15 clayBondTensileStrength=8e5:2e6:log")
    p = subprocess.run(["sh", calibrate, "hard-dry", out], capture_output=True, text=True, cwd=ROOT, env=e, timeout=120)
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 2 and len(lines) == 1 and "--param + 2 = 4" in lines[0] and not os.path.exists(out),
          f"PARAMS=coefficientFriction=... BUDGET=1 calibrate-in-shear.sh: exit {p.returncode}, {lines[-1] if lines else ''!r}")


if __name__ == "__main__":
    main()
    finish()
