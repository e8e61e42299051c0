#!/usr/bin/python3
"""Every command-line entry point (postprocess/*.py and clay-soil) refuses bad input the same
way, before it runs anything: exit status 2, one line on stderr that names the tool, the
argument and its value, no traceback, and no output folder made. `--help` works for each.
A new postprocess/*.py that is not listed here fails this test, so that it gets its checks.

usage: test_cli_entry_points.py CLAY_SOIL LIGGGHTS_CLAY
"""
import glob
import os
import re
import subprocess
import sys

from clay_checks import check, finish, work_dir

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
SOIL = os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")
SECTIONS = ("Syntax", "Examples", "Description", "Restrictions", "Related commands", "Default")


def main():
    clay_soil, exe = sys.argv[1], sys.argv[2]
    work = work_dir("cli")
    out = os.path.join(work, "never-made")
    bad_csv = os.path.join(work, "bad.csv")
    with open(bad_csv, "w") as f:
        f.write("strain,stress_kPa\n0,0\n0.01,abc\n0.02,5\n")
    common = ["--exe", exe]
    # tool -> [(arguments, the words the one line must hold)]
    cases = {
        "tillage_runner.py": [
            (["--travel", "0.8", "--out", out], ["--travel = 0.8", "(0, 0.65]"]),
            (["--speed", "-1", "--out", out], ["--speed = -1", "(0, 5]"]),
            (["--cases", "chisel:mud", "--out", out], ["--cases", "unknown soil 'mud'"]),
            (["--scale", "0", "--out", out], ["--scale = 0", "(0, 1]"]),
            (["--exe", "/nonexistent", "--cases", "chisel:hard-dry", "--out", out], ["--exe = /nonexistent"]),
            (["--compare-with", work, "--out", out], ["--compare-with = " + work, "cases/*/summary.json"]),
        ],
        "calibrate.py": [
            (["--param", "clayCohesionK3=2:1", "--target-peak-kpa", "300", "--run-dir", out] + common,
             ["--param", "LO < HI"]),
            (["--param", "clayK3=0.001:0.002", "--target-peak-kpa", "300", "--run-dir", out] + common,
             ["--param = clayK3", "no fix property/global"]),
            (["--param", "clayCohesionK3=0.001:0.002", "--experiment", bad_csv, "--run-dir", out] + common,
             ["--experiment", "row 3"]),
            (["--param", "clayCohesionK3=0.001:0.002", "--target-peak-kpa", "-300", "--run-dir", out] + common,
             ["--target-peak-kpa = -300"]),
        ],
        "calibrate_states.py": [
            (["--out", out, "--states", "mud"], ["--states = mud", "unknown state"]),
            (["--out", out, "--k3-range", "3:1"], ["--k3-range", "0 < LO < HI"]),
        ],
        "triaxial.py": [
            (["--soil", SOIL, "--radius", "0.004", "--sigma3", "-25e3", "--out", out] + common, ["--sigma3"]),
            (["--soil", SOIL, "--radius", "0.004", "--seed", "-1", "--out", out] + common, ["--seed = -1"]),
        ],
        "triaxial_scatter.py": [
            ([work, "--out", out], ["RUN = " + work, "two packings"]),
            ([work, out, "--out", out], ["RUN = " + work, "sigma3_0"]),
        ],
        "calibrate_joint.py": [
            (["--soil", SOIL, "--param", "clayBondShearRatio=0.5:1", "--radius", "0.004", "--sigma3", "50e3", "70e3",
              "--run-dir", out] + common, ["--sigma3", "must include 0"]),
            (["--soil", SOIL, "--param", "clayBondShearRatio=0.5:1", "--radius", "0.004", "--sigma3", "0", "70e3",
              "--run-dir", out] + common, ["--sigma3 = 0 70000", "two confining stresses"]),
            (["--soil", SOIL, "--param", "clayBondShearRatio=0.5:1", "--radius", "0.004", "--packings", "17",
              "--run-dir", out] + common, ["--packings = 17", "in [1, 16]"]),
            (["--soil", SOIL, "--param", "clayBondShearRatio=1:0.5", "--radius", "0.004", "--run-dir", out] + common,
             ["--param", "LO < HI"]),
            (["--soil", SOIL, "--param", "clayBondShearRatoi=0.5:1", "--radius", "0.004", "--run-dir", out] + common,
             ["--param = clayBondShearRatoi", "peratomtypepair parameter of model clay"]),
            (["--soil", SOIL, "--param", "clayBondShearRatio=0.5:1", "--radius", "0.004", "--budget", "2",
              "--run-dir", out] + common, ["--budget = 2", ">= the number of --param + 2"]),
            (["--soil", SOIL, "--param", "clayBondShearRatio=0.5:1", "--radius", "0.004", "--strain-end", "0.5",
              "--run-dir", out] + common, ["--strain-end = 0.5"]),
        ],
        "shear_box.py": [
            (["--soil", SOIL, "--radius", "0.004", "--sigma", "-25e3", "--out", out] + common, ["--sigma"]),
        ],
        "tillage_metrics.py": [
            ([work, "drill", "hard-dry"], ["tool = drill", "unknown tool"]),
            ([work, "chisel", "hard-dry"], ["case = " + work, "bin.txt"]),
        ],
        "bed_lift.py": [
            ([out], ["case = " + out, "no such folder"]),
            ([work, "--band", "0"], ["--band = 0"]),
        ],
        "packing.py": [
            ([bad_csv], ["dump = " + bad_csv]),
            ([bad_csv, "--box", "1", "0", "0", "1", "0", "1"], ["--box", "LO must be below"]),
        ],
        "plot_ucs.py": [([work], ["run = " + work, "ucs_raw.csv"])],
        "plot_column.py": [([work, work, "x.png"], ["cohesive_dir = " + work, "column.csv"])],
        "plot_contact_law.py": [(["--nope"], ["--nope"])],
        "mass_scale_table.py": [([work, "4"], ["must include 1"]), ([work, "1"], ["out = " + work])],
        "timestep_table.py": [([work, "10"], ["must include 15"]), ([work, "15"], ["out = " + work])],
        "bin_phases.py": [
            ([out], ["bin = " + out, "no such folder"]),
            ([work], ["bin = " + work, "log.lammps"]),
        ],
        "segment_cost.py": [
            ([out], ["CASE = " + out, "no such folder"]),
            ([work], ["CASE = " + work, "segments.csv"]),
        ],
        "paraview_case.py": [([out], ["CASE = " + out]), ([work, "--screenshot", "x.jpg"], ["--screenshot = x.jpg"])],
    }
    listed = set(cases)
    present = {os.path.basename(p) for p in glob.glob(os.path.join(ROOT, "postprocess", "*.py"))}
    check(present == listed, f"every postprocess/*.py entry point is checked here "
                             f"(not listed: {sorted(present - listed)}, gone: {sorted(listed - present)})")
    runs = [(tool, [PY, os.path.join(ROOT, "postprocess", tool)]) for tool in sorted(cases)]
    runs.append(("clay-soil", [clay_soil]))
    cases["clay-soil"] = [(["--density", "-1", "--water", "20"], ["--density"]),
                          (["--density", "1.2"], ["--water"])]
    for tool, cmd in runs:
        p = subprocess.run(cmd + ["--help"], capture_output=True, text=True, cwd=ROOT)
        check(p.returncode == 0 and "usage" in (p.stdout + p.stderr).lower(), f"{tool} --help: exit {p.returncode}")
        # its reference page: the engine's sections, and every option --help lists
        page = os.path.join(ROOT, "docs", "reference", (tool[:-3] if tool.endswith(".py") else tool) + ".md")
        text = open(page).read() if os.path.exists(page) else ""
        sections = [s for s in SECTIONS if f"\n## {s}\n" not in text]
        options = sorted(set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]+)", p.stdout)) - {"--help"})
        undocumented = [o for o in options if f"`{o}" not in text]
        check(text and not sections and not undocumented,
              f"{tool}: docs/reference page with every section (missing: {sections}) and option "
              f"(missing: {undocumented})")
        for argv, words in cases[tool]:
            p = subprocess.run(cmd + argv, capture_output=True, text=True, cwd=ROOT, timeout=120)
            lines = p.stderr.strip().splitlines()
            name = tool[:-3] if tool.endswith(".py") else tool
            ok = (p.returncode == 2 and len(lines) == 1 and "Traceback" not in p.stderr
                  and lines[0].startswith((name, tool)) and all(w in lines[0] for w in words)
                  and not os.path.exists(out))
            check(ok, f"{tool} {' '.join(argv)[:70]}: exit {p.returncode}, {lines[-1] if lines else ''!r}")


if __name__ == "__main__":
    main()
    finish()
