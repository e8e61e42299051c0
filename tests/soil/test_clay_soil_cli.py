#!/usr/bin/python3
"""The clay-soil command line: exit codes, JSON, deck fragment, errors."""
import json
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1]
failures = []


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


rc, out, err = run("--density", "1.4", "--water", "10")
expect(rc == 0, "table run exits 0")
expect("Young's modulus" in out and "119.82" in out, "table shows E = 119.82 MPa")
expect("WARNING: extrapolation" in out, "table warns about extrapolation")

rc, out, err = run("--density", "1.4", "--water", "10", "--json")
expect(rc == 0, "json run exits 0")
j = json.loads(out)
expect(abs(j["youngs_modulus_MPa"] - 119.82) < 1e-9, "json E")
expect(abs(j["cohesion_kPa"] - 163.0) < 1e-9, "json cohesion")
expect(any("extrapolation" in w for w in j["warnings"]), "json warnings list extrapolation")
expect(j["errors"] == [], "no errors for hard-dry")
# snake_case keys, a unit (if any) as the suffix: youngs_modulus_MPa, cohesion_kPa, ...
import re  # noqa: E402
key = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*(_(MPa|kPa|Pa|g_cm3|kg_m3|m|deg|percent))?$")
bad_keys = [k for k in j if not key.match(k)]
expect(not bad_keys, f"JSON keys are snake_case with a unit suffix ({bad_keys})")
for key in ("clay_cohesion_Pa", "youngs_modulus_Pa", "particle_density_kg_m3"):
    expect(key in j, "json has " + key)

rc, out, _ = run("--density", "1.4", "--water", "10", "--json", "--stiffness-factor", "10")
stiff = json.loads(out) if rc == 0 else {}
expect(rc == 0 and abs(stiff["youngs_modulus_Pa"] / (10 * j["youngs_modulus_Pa"]) - 1) < 1e-9
       and stiff["stiffness_factor"] == 10
       and abs(stiff["clay_cohesion_k3_soil"] * 10 / j["clay_cohesion_k3_soil"] - 1) < 1e-9,
       "--stiffness-factor 10: E x 10, k3 / 10 (json)")

rc, out, _ = run("--density", "1.2", "--water", "18", "--json")
expect(rc == 0 and not any("extrapolation" in w for w in json.loads(out)["warnings"]),
       "friable is inside the fitted range")

with tempfile.TemporaryDirectory() as d:
    frag = os.path.join(d, "f.liggghts")
    rc, _, _ = run("--density", "1.4", "--water", "10", "--liggghts", frag)
    text = open(frag).read()
    expect(rc == 0, "fragment run exits 0")
    expect("# WARNING: extrapolation" in text, "fragment carries the warning")
    for name in ("youngsModulus", "poissonsRatio", "coefficientFriction", "clayDampingRatio",
                 "clayCohesion", "clayElasticLimit"):
        expect(f"property/global {name} " in text, "fragment defines " + name)
    coeff = os.path.join(d, "mine.txt")
    open(coeff, "w").write("youngs_modulus 30 10 0 0\n")
    rc, out, _ = run("--density", "1.2", "--water", "18", "--json", "--coefficients", coeff)
    expect(rc == 0 and abs(json.loads(out)["youngs_modulus_MPa"] - 42.0) < 1e-9,
           "user coefficient file replaces E")
    open(coeff, "w").write("youngs_modulus 30 ten\n")
    rc, _, err = run("--density", "1.2", "--water", "18", "--coefficients", coeff)
    expect(rc == 2 and "mine.txt:1" in err and len(err.strip().splitlines()) == 1,
           "bad coefficient file: one line with file:line, exit 2")
    rc, _, err = run("--density", "0.8", "--water", "40", "--liggghts", frag + "2")
    expect(rc == 2 and not os.path.exists(frag + "2"), "non-physical: exit 2, no fragment")

for args, what in ((("--density", "0", "--water", "10"), "density 0"),
                   (("--density", "-1", "--water", "10"), "negative density"),
                   (("--density", "1.2", "--water", "-3"), "negative water"),
                   (("--density", "abc", "--water", "10"), "non-number"),
                   (("--density", "nan", "--water", "10"), "nan"),
                   (("--density", "1.2", "--water", "18", "--frobnicate"), "unknown option"),
                   (("--density", "1.2"), "missing water"),
                   (("--density", "1.2", "--water", "18", "--pan-top", "0.1"), "half a profile"),
                   (("--density", "1.2", "--water", "18", "--stiffness-factor", "0"), "stiffness factor 0")):
    rc, out, err = run(*args)
    expect(rc == 2 and "error" in err and len(err.strip().splitlines()) == 1,
           f"{what}: one line, exit 2: {err.strip()!r}")

rc, out, _ = run("--density", "0.8", "--water", "40", "--json")
expect(rc == 2 and any("Young" in e for e in json.loads(out)["errors"]), "E < 0: exit 2, named")

print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
