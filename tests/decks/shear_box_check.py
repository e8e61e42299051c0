#!/usr/bin/python3
"""Tier 3: the virtual direct shear box (input/shearbox/, postprocess/shear_box.py)
on a coarse specimen (r = 4 mm, the mould 20 r = 10 diameters across): one
specimen prepared by the shared preparation, sheared at two normal stresses
serially and at one of them again on 2 MPI ranks, a short way (3 % of the box).
Checks the CSV, that the servo holds the normal stress, that the shear stress
rises from the start and is larger under the larger normal stress, that the
2-rank run gives the same curve within the spread of a granular test, the
fit's output, and the errors on a normal stress <= 0 and on a box narrower
than 10 sphere diameters.

usage: shear_box_check.py build/liggghts-clay
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from clay_workflow.lab.shear import read_curve, summarize
from clay_checks import check, finish, work_dir
from clay_workflow.io.liggghts import ENV

exe = os.path.abspath(sys.argv[1])


def deck(variables, np=1):
    cmd = [exe, "-in", "input/shearbox/shearbox.liggghts", "-echo", "none", "-log", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    return subprocess.run(cmd, cwd=ROOT, env=ENV, capture_output=True, text=True, errors="replace")


tmp = work_dir("shear")
soil = os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")
common = ["--soil", soil, "--radius", "0.004", "--box", "0.08", "--shear-end", "0.03", "--exe", exe]

# bad input first (cheap): the deck stops before any step
for what, var, name in (("sigmaN = 0", {"sigmaN": 0}, "sigmaN"),
                        ("a box of 8 diameters", {"sigmaN": 5e4, "L": 0.064}, "L = 0.064"),
                        ("a specimen height / side of 2", {"sigmaN": 5e4, "heightRatio": 2}, "heightRatio = 2"),
                        ("a gap of two radii", {"sigmaN": 5e4, "gapRatio": 2}, "gapRatio = 2")):
    p = deck(dict({"r": 0.004, "out": tmp}, **var))
    err = [line for line in (p.stdout + p.stderr).splitlines() if "ERROR" in line]
    check(p.returncode != 0 and err and name in err[0] and "Step" not in p.stdout,
          f"{what} stops with an error naming it: {err[0] if err else (p.stdout + p.stderr)[-300:]!r}")

# the script's bad input: one line naming it, exit status 2, no traceback, nothing run
script = [sys.executable, os.path.join(ROOT, "postprocess", "shear_box.py")]
never = os.path.join(tmp, "never")
for args, name in ((["--sigma", "-25e3", "50e3"], "--sigma = -25000"), (["--sigma", "50e3"], "--sigma"),
                   (["--box", "0.05"], "--box = 0.05"), (["--shear-end", "0.5"], "--shear-end"),
                   (["--pour-pass", "3"], "--pour-pass"), (["--soil", "nothing.liggghts"], "--soil = nothing"),
                   (["--height-ratio", "0.2"], "--height-ratio = 0.2"),
                   (["--gap-ratio", "2"], "--gap-ratio = 2")):
    base = {"--soil": soil, "--radius": "0.004", "--out": never, "--exe": exe}
    argv = [x for k, v in base.items() if k not in args for x in (k, v)] + args
    p = subprocess.run(script + argv, cwd=ROOT, env=ENV, capture_output=True, text=True)
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 2 and len(lines) == 1 and name in lines[0] and "Traceback" not in p.stderr
          and not os.path.exists(os.path.join(never, "specimen")),
          f"script: {' '.join(args)} is one line naming it, exit 2: {p.stderr.strip()!r}")

# two normal stresses, serial, through the script (it prepares the specimen once)
out = os.path.join(tmp, "serial")
p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "shear_box.py"), *common,
                    "--sigma", "50e3", "200e3", "--jobs", "2", "--out", out],
                   cwd=ROOT, env=ENV, capture_output=True, text=True, errors="replace")
print(p.stdout[-800:], p.stderr[-2000:])
check(p.returncode == 0, "shear_box.py prepares, shears at 50 and 200 kPa and fits")
if p.returncode == 0:
    runs = {}
    for s in (50, 200):
        u, tau, sig, top = read_curve(os.path.join(out, f"sigma_{s}"))
        runs[s] = summarize(u, tau, sig, top)
        check(all(abs(x / s - 1) < 0.05 for x in sig[len(sig) // 4:]),
              f"{s} kPa: the servo holds the normal stress within 5 % "
              f"({min(sig):.1f}-{max(sig):.1f} kPa)")
        # (the first record may be a little below 0: the stresses locked in by the preparation)
        check(tau[2] > max(tau[0], 0.0), f"{s} kPa: the shear stress rises from the start "
                                   f"({tau[0]:.1f}, {tau[2]:.1f} kPa)")
    check(runs[200]["peak_kPa"] > runs[50]["peak_kPa"],
          f"larger normal stress, larger peak ({runs[50]['peak_kPa']:.0f} and "
          f"{runs[200]['peak_kPa']:.0f} kPa)")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(all(k in summary["peak_fit"] for k in ("c_kPa", "phi_deg", "c_se_kPa", "phi_se_deg")),
          f"summary.json has the fit (c {summary['peak_fit']['c_kPa']:.0f} kPa, "
          f"phi {summary['peak_fit']['phi_deg']:.1f} deg)")
    check(os.path.getsize(os.path.join(out, "shear.png")) > 10000, "shear.png drawn")

    # the same specimen at 200 kPa on 2 ranks
    two = os.path.join(tmp, "two")
    os.makedirs(two)
    p2 = deck({"r": 0.004, "L": 0.08, "shearEnd": 0.03, "sigmaN": 200e3, "soil": soil, "out": two,
               "prepare": 0, "specimen": os.path.join(out, "specimen", "specimen.restart")}, np=2)
    check(p2.returncode == 0 and "shear box: done" in p2.stdout,
          "the prepared specimen shears on 2 ranks" + ("" if p2.returncode == 0 else
                                                      f": {(p2.stdout + p2.stderr)[-600:]}"))
    if p2.returncode == 0:
        s2 = summarize(*read_curve(two))
        ratio = s2["peak_kPa"] / runs[200]["peak_kPa"]
        check(0.8 < ratio < 1.25, f"2 ranks: peak {s2['peak_kPa']:.0f} kPa, serial "
                                  f"{runs[200]['peak_kPa']:.0f} kPa (ratio {ratio:.3f})")

finish()
