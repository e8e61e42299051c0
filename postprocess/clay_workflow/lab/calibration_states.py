"""Calibrates the paper's soil states and checks them on the shear box.

For every state: postprocess/calibrate.py fits clayCohesionK3 on specimens of
the bin's top-layer spheres, each prepared with its candidate's parameters and
pressed until it has the state's dry bulk density (the one preparation,
input/common/compaction.liggghts), which measures the state's compaction
stress for those parameters, so that the specimen's
unconfined-compression peak is the state's q_u = 2 c tan(45 deg + phi/2)
(Table 2's c and phi); then, without refitting, postprocess/shear_box.py
shears the calibrated set, pressed to that stress, at four normal stresses and
fits c and phi. The fragments it writes carry the stress
(clayCompactionStressUpper/Lower), so that every bin of the state is pressed
to it: the same bonds as the specimen's. Writes

  input/soils/calibrated/<state>.liggghts   the soil fragment with the fitted
                                            values, headed by the command and data
  OUT/summary.json                          one object per state (and
                                            docs/results/calibration/ with --publish)

Resumable: both tools skip what they finished (same OUT, same inputs).

  postprocess/calibrate_states.py --out out/calibration-states [--states hard-dry,friable]
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

from ..io.cli import Parser, check_executable, refuse, run_main
from ..io.deck_io import fix_prefix, property_line, read_fragment
from ..io.interface import CALIBRATED_VARIABLES, CALIBRATED_WRITER, STANDIN_HEADER
from ..io.liggghts import error_line
from .packing import coordination, read_dump
from ..io.paths import DEFAULT_EXE, ROOT
from .shear import read_curve as shear_curve, summarize as shear_summarize
from .ucs import read_curve, summarize

TOOL = "calibrate_states"

PY = sys.executable
# the paper's states (section 2.2) and the soil fragments they start from; the
# hardpan's lower layer is the hard-dry state (1.4 g/cm3, 10 %), so its
# calibration is hard-dry's
STATES = {"soft-wet": "soft-wet", "friable": "friable", "hard-dry": "hard-dry",
          "hardpan-upper": "hardpan-upper"}
SAME_AS = {"hardpan-lower": "hard-dry"}
# ASTM D2166: the unconfined compressive strength is the peak stress, or the stress at 15 %
# axial strain where the specimen has not failed by then
ASTM_STRAIN = 0.15
# the calibrated states of the hardpan profile's upper and lower layer (input/soils/hardpan.liggghts)
PROFILE_LAYERS = ("hardpan-upper", "hard-dry")


def ucs_strength_measured(ucs):
    """Whether a UCS summary (ucs.summarize) measures the strength as ASTM D2166 defines it:
    the specimen failed, or the test reached 15 % axial strain. The strain is counted from the
    platen's first touch and recorded every few hundredths of a per cent, so a test run to 15 %
    has its last record up to one record interval short of it (14.99 %): that one counts."""
    return bool(ucs["failed"]) or ucs["strain_end"] >= ASTM_STRAIN - ucs["strain_step"]


def state_targets(fragment):
    v, props = read_fragment(fragment)
    c, phi = v["clayCohesionUpperKPa"], v["clayFrictionAngleUpperDeg"]
    return {"c_target_kPa": c, "phi_target_deg": phi, "q_u_target_kPa": v["clayUcsUpperKPa"],
            # Table 2's E: the contacts' modulus over the stiffness factor (clay-soil --stiffness-factor)
            "E_target_MPa": v["clayYoungsUpper"] / v["clayStiffnessFactor"] / 1e6,
            "stiffness_factor": v["clayStiffnessFactor"], "k3_start": props["clayCohesionK3"][0][0]}


def variant_fragment(soil, dest, clay_soil, extra):
    """The state's fragment written again by clay-soil with the options `extra` added
    (--brittle-bonds 1, --stiffness-factor F): the command is the one in the fragment's
    header, so nothing else can differ."""
    head = open(soil, encoding="utf-8").readline()
    marker = "written by: "
    if marker not in head:
        raise SystemExit(f"calibrate_states: {soil} has no 'written by:' header to regenerate it from")
    argv = head.split(marker, 1)[1].split()[1:]
    if not os.path.exists(clay_soil):
        raise SystemExit(f"calibrate_states: --clay-soil {clay_soil} does not exist (build it: scripts/build.sh)")
    subprocess.run([clay_soil] + argv + extra + ["--liggghts", dest], check=True, stdout=subprocess.DEVNULL)
    return dest


class StateFailed(Exception):
    """A step of one state's calibration failed: the others go on, the summary says so."""


def recorded_command(cmd, out):
    """The command as the summary and the fragment record it: the output folder as OUT, the
    repository's files relative to it (also when it ran from a copy of the repository)."""
    text = " ".join(cmd).replace(os.path.abspath(out) + os.sep, "OUT/").replace(ROOT + os.sep, "")
    return re.sub(r"\S*/(input/soils/\S+)", r"\1", text)


def run(cmd, log):
    print("  $ " + " ".join(cmd), flush=True)
    with open(log, "a", encoding="utf-8") as f:
        rc = subprocess.run(cmd, cwd=ROOT, stdout=f, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        text = open(log, errors="replace", encoding="utf-8").read()
        raise StateFailed(f"{os.path.basename(cmd[1])} failed ({rc}), see {log}: "
                          + (error_line(text) if "ERROR" in text or "error" in text else
                             text.strip().splitlines()[-1] if text.strip() else "no output"))


def best_run(run_dir):
    """The calibration's best candidate: its parameters and its UCS curve's summary."""
    best = json.load(open(os.path.join(run_dir, "best.json"), encoding="utf-8"))
    for key in os.listdir(os.path.join(run_dir, "runs")):
        folder = os.path.join(run_dir, "runs", key)
        p = os.path.join(folder, "params.json")
        if os.path.exists(p) and json.load(open(p, encoding="utf-8")) == best["params"]:
            return best, summarize(*read_curve(folder)), folder
    raise SystemExit(f"calibrate_states: {run_dir}/best.json names no run of runs/")


def packing_state(packing_txt):
    """Dry bulk density (g/cm^3) and porosity (-) of input/common/packing.liggghts' report, the
    mean coordination number (contacts per sphere) of the dump beside it, and for a lab
    specimen how it was pressed: the stress the press stopped at (Pa) and the dry bulk
    density under the platen then (kg/m^3), which the preparation decks append."""
    words = open(packing_txt, encoding="utf-8").read().split()
    _, radius, pos = read_dump(packing_txt + ".dump")
    state = {"bulk_density_dry_g_cm3": float(words[words.index("bulk_density_dry_g_cm3") + 1]),
             "porosity": float(words[words.index("porosity") + 1]),
             "coordination": coordination(radius, pos)[0]}
    for key in ("compaction_stress_Pa", "pressed_dry_density_kg_m3"):
        if key in words:
            state[key] = float(words[words.index(key) + 1])
    return state


def prepared_fragment(soil, dest, stress):
    """The soil fragment with the state's compaction stress (Pa) that its UCS specimen was
    pressed to when it reached the state's density: every deck that includes it presses
    its soil to that stress (input/common/compaction.liggghts), whatever its radii. A soil
    fragment that carries its compaction stress already was pressed to it, and keeps it."""
    variables, _ = read_fragment(soil)
    if all(name in variables for name in CALIBRATED_VARIABLES):
        text = open(soil, encoding="utf-8").read()
    else:
        text = open(soil, encoding="utf-8").read() + (
            "\n# the state's compaction stress, Pa: its UCS specimen reached the state's dry bulk density\n"
            "# at it (postprocess/calibrate_states.py); every deck presses this soil to it\n"
            + "".join(f"variable {name} equal {stress:.10g}\n" for name in CALIBRATED_VARIABLES))
    if not os.path.exists(dest) or open(dest, encoding="utf-8").read() != text:
        open(dest, "w", encoding="utf-8").write(text)
    return dest


def profile_fragment(profile, upper, lower):
    """The calibrated two-layer profile (input/soils/hardpan.liggghts) from the calibrated
    fragments of its two states: each layer's fitted soil-soil k3 and compaction stress; the
    pair across the layer boundary takes the upper (weaker) layer's k3, as clay-soil does
    for the profile (src/soil/soil_report.cpp); the tool pairs keep the profile's. Only k3
    is fitted by this calibration: a calibrated fragment with other fitted properties is
    refused rather than half carried over."""
    _, pp = read_fragment(profile)
    fitted = {}
    for layer, path in (("upper", upper), ("lower", lower)):
        v, props = read_fragment(path)
        text = open(path, encoding="utf-8").read()
        names = sorted(set(re.findall(r"^fix cal_(\w+) ", text, flags=re.M)))
        if names != ["clayCohesionK3"]:
            raise SystemExit(f"calibrate_states: {path} fits {names}; the profile composer carries only "
                             "clayCohesionK3")
        missing = [n for n in CALIBRATED_VARIABLES if n not in v]
        if missing:
            raise SystemExit(f"calibrate_states: {path} has no {', '.join(missing)}: not a calibrated fragment "
                             f"(written by {CALIBRATED_WRITER})")
        fitted[layer] = (props["clayCohesionK3"][0][0], v["clayCompactionStressUpper"])
    k3 = [row[:] for row in pp["clayCohesionK3"]]
    k3[0][0] = k3[0][1] = k3[1][0] = fitted["upper"][0]
    k3[1][1] = fitted["lower"][0]
    return (f"# calibrated two-layer profile (postprocess/calibrate_states.py): {os.path.relpath(profile, ROOT)}\n"
            f"# with the upper layer of {os.path.relpath(upper, ROOT)} and the lower layer of "
            f"{os.path.relpath(lower, ROOT)}\n"
            f"# (their headers give the fits and the checks they fail)\n\n"
            + open(profile, encoding="utf-8").read()
            + "\n# fitted values: soil-soil k3 of each layer (across the boundary: the upper's)\n"
            + property_line("clayCohesionK3", k3, fix_prefix(profile))
            + "# each layer's compaction stress, Pa (the one preparation, docs/calibration.md)\n"
            + f"variable {CALIBRATED_VARIABLES[0]} equal {fitted['upper'][1]:.10g}\n"
            + f"variable {CALIBRATED_VARIABLES[1]} equal {fitted['lower'][1]:.10g}\n")


def calibrated_fragment(state, soil, best_liggghts, command, summary):
    """The soil fragment with the fitted entries put in its own fix lines."""
    fitted = open(best_liggghts, encoding="utf-8").read()
    lines = [f"# calibrated soil state {state} (postprocess/calibrate_states.py)",
             f"# command: {command}",
             f"# UCS peak {summary['ucs_peak_kPa']:.1f} kPa against q_u {summary['q_u_target_kPa']:.1f} kPa; "
             f"E50 {summary['e50_MPa']:.2f} MPa against E {summary['E_target_MPa']:.1f} MPa",
             f"# shear box c {summary['shear_c_kPa']:.1f} kPa (state {summary['c_target_kPa']:g}), "
             f"phi {summary['shear_phi_deg']:.2f} deg (state {summary['phi_target_deg']:g})",
             f"# parameters: {json.dumps(summary['parameters'])}",
             f"# pressed to {summary['compaction_stress_kPa']:.1f} kPa, where the UCS specimen reached "
             f"{summary['specimen_pressed_density']:.3f} g/cm^3 dry (the one preparation, docs/calibration.md)"]
    if "checks" in summary:
        failed = [k for k, ok in summary["checks"].items() if not ok]
        lines.append("# checks failed (docs/calibration.md): " + (", ".join(failed) if failed else "none"))
    lines.append("")
    return "\n".join(lines) + open(soil, encoding="utf-8").read() + "\n# fitted values\n" + \
        "".join(l + "\n" for l in fitted.splitlines() if not l.startswith("#"))


def standin_fragment(state, soil, reason):
    """The stand-in for a state that could not be calibrated: its uncalibrated fragment under a
    header that says so and why. It carries no compaction stress, so its bins are pressed as an
    uncalibrated fragment's (to the bound, compactionFactor x q_u), and the runner marks every
    case with it (deck_io.calibration_status)."""
    return (f"{STANDIN_HEADER}: {state} (postprocess/calibrate_states.py)\n"
            f"# why: {reason}\n"
            "# This is the uncalibrated fragment below, unchanged, so that the paper's matrix runs with\n"
            "# every state; results with it are marked 'stand-in' (docs/calibration.md).\n\n"
            + open(soil, encoding="utf-8").read())


def publish_standins(summary, soils_dir, dest):
    """Writes dest/<state>.liggghts for every state of the published summary that is not
    calibrated (calibrated: false); returns their names. A calibrated fragment there for
    such a state is an error (the summary and the fragments disagree), never overwritten."""
    written = []
    for state, r in sorted(summary.items()):
        path = os.path.join(dest, f"{state}.liggghts")
        if r.get("calibrated") is False and state in STATES:
            if os.path.exists(path) and not open(path, encoding="utf-8").readline().startswith(STANDIN_HEADER):
                raise SystemExit(f"calibrate_states: {path} is a calibrated fragment but the summary says "
                                 f"{state} is not calibrated: publish its calibration again")
            with open(path, "w", encoding="utf-8") as f:
                f.write(standin_fragment(state, os.path.join(soils_dir, f"{STATES[state]}.liggghts"), r["error"]))
            written.append(state)
    return written


def k3_range(spec):
    """(LO, HI) of --k3-range LO:HI, factors of the start, 0 < LO < HI."""
    try:
        lo, hi = (float(x) for x in spec.split(":"))
    except ValueError:
        refuse(TOOL, "--k3-range", repr(spec), "must be LO:HI, two numbers")
    if not 0 < lo < hi < float("inf"):
        refuse(TOOL, "--k3-range", repr(spec), "the factors of the start must be 0 < LO < HI")
    return lo, hi


def bin_packings(spec):
    """{state: packing.txt} of --bin-packing STATE=PATH[,STATE=PATH]; each file must exist."""
    bins = {}
    for item in (x for x in (spec or "").split(",") if x):
        state, _, path = item.partition("=")
        if state not in STATES:
            refuse(TOOL, "--bin-packing", repr(item), f"unknown state {state} (known: {', '.join(STATES)})")
        if not os.path.isfile(path):
            refuse(TOOL, "--bin-packing", repr(item), "PATH must be a bin's packing.txt (no such file)")
        bins[state] = path
    return bins


def check_arguments(a):
    """The options' ranges and the files and executables the runs need, before any run."""
    for option, value, what in (("--radius", a.radius, "the sphere radius, m"),
                                ("--diameter", a.diameter, "the specimen diameter, m"),
                                ("--height", a.height, "the specimen height, m")):
        if not (value > 0 and math.isfinite(value)):
            refuse(TOOL, option, value, f"{what}, must be > 0")
    if a.radius >= a.diameter / 4:
        refuse(TOOL, "--radius", a.radius, f"must be below a quarter of the --diameter {a.diameter:g} m")
    if a.height < a.diameter:
        refuse(TOOL, "--height", a.height, f"the specimen must be at least as tall as wide (--diameter {a.diameter:g} m)")
    for option, value in (("--strain-end", a.strain_end), ("--shear-end", a.shear_end)):
        if not (0 < value <= 0.5):
            refuse(TOOL, option, value, "must be in (0, 0.5]")
    for option, value in (("--rounds", a.rounds), ("--jobs", a.jobs)):
        if value < 1:
            refuse(TOOL, option, value, "must be >= 1")
    if not (0.1 <= a.stiffness_factor <= 100):  # clay-soil's range
        refuse(TOOL, "--stiffness-factor", a.stiffness_factor, "the stiffness factor F, -, must be in [0.1, 100]")
    k3_range(a.k3_range)
    bin_packings(a.bin_packing)
    if a.brittle_bonds or a.stiffness_factor != 1.0:
        check_executable(TOOL, a.clay_soil, "--clay-soil")
    if not a.publish_only:
        check_executable(TOOL, DEFAULT_EXE, "the build's liggghts-clay")


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0],
                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--out", required=True)
    ap.add_argument("--states", default=",".join(STATES), help="comma-separated (default: all)")
    ap.add_argument("--radius", type=float, default=0.00425, help="sphere radius, m (the bin's top layer)")
    ap.add_argument("--diameter", type=float, default=0.1, help="UCS specimen diameter, m")
    ap.add_argument("--height", type=float, default=0.2, help="UCS specimen height, m")
    ap.add_argument("--k3-range", default="0.3:3", help="search range of clayCohesionK3 as factors of the start")
    ap.add_argument("--k3-start", default="",
                    help="STATE=K3[,STATE=K3]: start the search there, not at the fragment's k3 (to narrow a "
                         "search around an earlier fit with a small --k3-range; the command is recorded)")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--strain-end", type=float, default=ASTM_STRAIN,
                    help="UCS: axial strain at the end of each test (default 0.15, ASTM D2166's strength "
                         "of a specimen that does not fail: friable's curve still rose at 0.04 and 0.08)")
    ap.add_argument("--shear-end", type=float, default=0.3,
                    help="shear box: final displacement / box side (0.3: the first calibration's boxes had "
                         "not failed at 0.15)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--bin-packing", help="packing.txt of a bin of this soil (for bin_bulk_density), "
                                          "STATE=PATH[,STATE=PATH]")
    ap.add_argument("--brittle-bonds", action="store_true",
                    help="calibrate with brittle bonds (clay-soil --brittle-bonds 1): a bond that slides breaks")
    ap.add_argument("--stiffness-factor", type=float, default=1.0,
                    help="contacts F times stiffer than Table 2's E (clay-soil --stiffness-factor F; "
                         "the elastic limit and k3 / F), at dt / sqrt(F)")
    ap.add_argument("--clay-soil", default=os.path.join(ROOT, "build", "clay-soil"),
                    help="the clay-soil executable (for --brittle-bonds, --stiffness-factor)")
    ap.add_argument("--publish", action="store_true",
                    help="write input/soils/calibrated/ and docs/results/calibration/")
    ap.add_argument("--publish-only", action="store_true",
                    help="run nothing: write the stand-ins of the states docs/results/calibration/summary.json "
                         "says are not calibrated, and the calibrated hardpan profile")
    a = ap.parse_args(argv)
    check_arguments(a)
    if a.publish_only:
        a.publish, a.states = True, ""
    states = [s for s in a.states.split(",") if s]
    for s in states:
        if s not in STATES:
            refuse(TOOL, "--states", a.states, f"unknown state {s} (known: {', '.join(STATES)})")
    lo, hi = k3_range(a.k3_range)
    bins = bin_packings(a.bin_packing)
    k3_starts = {}
    for item in (x for x in a.k3_start.split(",") if x):
        state, _, value = item.partition("=")
        if state not in STATES:
            refuse(TOOL, "--k3-start", a.k3_start, f"unknown state {state} (known: {', '.join(STATES)})")
        try:
            k3_starts[state] = float(value)
        except ValueError:
            k3_starts[state] = float("nan")
        if not 0 < k3_starts[state] < float("inf"):
            refuse(TOOL, "--k3-start", a.k3_start, f"clayCohesionK3 of {state} must be a finite number > 0 (got {value!r})")
    os.makedirs(a.out, exist_ok=True)
    results = {}
    for state in states:
        soil = os.path.join(ROOT, "input", "soils", f"{STATES[state]}.liggghts")
        t = state_targets(soil)
        folder = os.path.join(a.out, state)
        os.makedirs(folder, exist_ok=True)
        extra = (["--brittle-bonds", "1"] if a.brittle_bonds else []) + \
            (["--stiffness-factor", f"{a.stiffness_factor:g}"] if a.stiffness_factor != 1.0 else [])
        if extra:
            soil = variant_fragment(soil, os.path.join(folder, "soil-variant.liggghts"), a.clay_soil, extra)
        k3_0 = k3_starts.get(state, t["k3_start"])
        print(f"[{state}] q_u {t['q_u_target_kPa']:.1f} kPa, k3 from {k3_0:.4g}", flush=True)
        ucs_dir = os.path.join(folder, "ucs")
        cal = [PY, "postprocess/calibrate.py", "--target-peak-kpa", f"{t['q_u_target_kPa']:.6g}",
               "--e50-weight", "0", "--strain-target", f"{a.strain_end:g}",
               "--param", f"clayCohesionK3={lo * k3_0:.4g}:{hi * k3_0:.4g}:log",
               "--start", f"clayCohesionK3={k3_0:.6g}", "--soil", soil,
               "--radius", str(a.radius), "--diameter", str(a.diameter), "--specimen-height", str(a.height),
               "--run-dir", ucs_dir, "--jobs", str(a.jobs),
               # a whole number of candidates per free core: every candidate prepares its specimen
               "--batch", str(max(3, 2 * a.jobs)), "--rounds", str(a.rounds)]
        shear_dir = os.path.join(folder, "shear")
        try:
            if not os.path.exists(os.path.join(ucs_dir, "best.json")):
                # the command as it ran (a later call may build another one: the record says what ran)
                open(os.path.join(folder, "command.txt"), "w", encoding="utf-8").write(" ".join(cal) + "\n")
                run(cal, os.path.join(folder, "calibrate.txt"))
            if os.path.exists(os.path.join(folder, "command.txt")):
                cal = open(os.path.join(folder, "command.txt"), encoding="utf-8").read().split()
            # the best candidate's specimen, prepared with the fitted parameters
            best, ucs, best_dir = best_run(ucs_dir)
            specimen = pressed = packing_state(os.path.join(best_dir, "packing.txt"))
            if "compaction_stress_Pa" not in pressed:
                raise StateFailed(f"{best_dir}/packing.txt does not say how the specimen was pressed "
                                  "(compaction_stress_Pa): prepared by decks older than the density criterion")
            soil = prepared_fragment(soil, os.path.join(folder, "soil-prepared.liggghts"),
                                     pressed["compaction_stress_Pa"])
            shear = [PY, "postprocess/shear_box.py", "--soil", soil,
                     "--params", os.path.join(ucs_dir, "best.liggghts"),
                     "--radius", str(a.radius), "--shear-end", f"{a.shear_end:g}", "--out", shear_dir,
                     "--jobs", str(a.jobs)]
            # the shear box checks the UCS fit it was run on: a refit (more rounds) makes it stale
            fit_of_shear = os.path.join(shear_dir, "ucs_fit.json")
            if not os.path.exists(os.path.join(shear_dir, "summary.json")):
                run(shear, os.path.join(folder, "shear.txt"))
                json.dump(best["params"], open(fit_of_shear, "w", encoding="utf-8"))
            elif not os.path.exists(fit_of_shear) or json.load(open(fit_of_shear, encoding="utf-8")) != best["params"]:
                raise StateFailed(f"{shear_dir} does not say it sheared the current UCS fit {best['params']} "
                                  f"(its {os.path.basename(fit_of_shear)}): delete it to shear the current fit")
        except StateFailed as e:
            print(f"[{state}] not calibrated: {e}", flush=True)
            results[state] = {"calibrated": False, "error": str(e), "q_u_target_kPa": t["q_u_target_kPa"],
                              "E_target_MPa": t["E_target_MPa"], "c_target_kPa": t["c_target_kPa"],
                              "phi_target_deg": t["phi_target_deg"], "command": recorded_command(cal, a.out)}
            continue
        bin_packing = packing_state(bins[state]) if state in bins else None
        sh = json.load(open(os.path.join(shear_dir, "summary.json"), encoding="utf-8"))
        fit = sh["peak_fit"]
        r = {"ucs_peak_kPa": ucs["peak_stress_kPa"], "q_u_target_kPa": t["q_u_target_kPa"],
             "e50_MPa": ucs["secant_modulus_MPa"], "E_target_MPa": t["E_target_MPa"],
             "shear_c_kPa": fit["c_kPa"], "shear_c_se_kPa": fit["c_se_kPa"],
             "shear_phi_deg": fit["phi_deg"], "shear_phi_se_deg": fit["phi_se_deg"],
             "c_target_kPa": t["c_target_kPa"], "phi_target_deg": t["phi_target_deg"],
             "specimen_bulk_density": specimen["bulk_density_dry_g_cm3"],
             "compaction_stress_kPa": specimen["compaction_stress_Pa"] / 1000,
             "specimen_pressed_density": specimen["pressed_dry_density_kg_m3"] / 1000,
             "bin_bulk_density": bin_packing["bulk_density_dry_g_cm3"] if bin_packing else None,
             "specimen_packing": specimen, "bin_packing": bin_packing,
             "radii_mm": [a.radius * 1000], "parameters": best["params"],
             "brittle_bonds": a.brittle_bonds, "stiffness_factor": t["stiffness_factor"], "calibrated": True}
        # a shear box that did not fail (the stress still rising at the end of the test)
        # gives lower bounds of c and phi, not a measured strength: its checks fail
        # (read from the curves: a summary written before 'failed' existed does not say)
        fails = {f"{run['sigma_target_kPa']:g}": shear_summarize(*shear_curve(
            os.path.join(shear_dir, f"sigma_{run['sigma_target_kPa']:g}")))["failed"] for run in sh["runs"]}
        r["shear_failed_at_kPa"] = fails
        failed = all(fails.values())
        # the unconfined compressive strength as ASTM D2166 defines it: the largest stress up
        # to 15 % axial strain; a curve still rising at the end of a shorter test gives only a
        # lower bound of it
        r["ucs_failed"] = ucs["failed"]
        measured = ucs_strength_measured(ucs)
        r["checks"] = {"ucs_strength_measured": measured,
                       "peak_within_10pct": measured and abs(r["ucs_peak_kPa"] / r["q_u_target_kPa"] - 1) <= 0.10,
                       "e50_within_25pct": abs(r["e50_MPa"] / r["E_target_MPa"] - 1) <= 0.25,
                       "shear_box_failed": failed,
                       "c_within_15pct": failed and abs(r["shear_c_kPa"] / r["c_target_kPa"] - 1) <= 0.15,
                       "phi_within_3deg": failed and abs(r["shear_phi_deg"] - r["phi_target_deg"]) <= 3.0}
        results[state] = r
        # paths relative to the repository, the output folder as OUT (it is the user's)
        r["command"] = recorded_command(cal, a.out)
        print(f"[{state}] peak {r['ucs_peak_kPa']:.1f} kPa (q_u {r['q_u_target_kPa']:.1f}), E50 {r['e50_MPa']:.2f} MPa "
              f"(E {r['E_target_MPa']:.1f}), shear c {r['shear_c_kPa']:.1f} kPa (c {r['c_target_kPa']:g}), "
              f"phi {r['shear_phi_deg']:.2f} deg (phi {r['phi_target_deg']:g}); checks {r['checks']}", flush=True)
        if a.publish:
            dest = os.path.join(ROOT, "input", "soils", "calibrated")
            os.makedirs(dest, exist_ok=True)
            with open(os.path.join(dest, f"{state}.liggghts"), "w", encoding="utf-8") as f:
                f.write(calibrated_fragment(state, soil, os.path.join(ucs_dir, "best.liggghts"), r["command"], r))
            docs = os.path.join(ROOT, "docs", "results", "calibration", state)
            os.makedirs(docs, exist_ok=True)
            for src, name in ((os.path.join(ucs_dir, "fit.png"), "ucs.png"),
                              (os.path.join(shear_dir, "shear.png"), "shear.png"),
                              (os.path.join(best_dir, "ucs_raw.csv"), "ucs_raw.csv")):
                if os.path.exists(src):
                    shutil.copy(src, os.path.join(docs, name))
    for other, same in SAME_AS.items():
        if same in results:
            results[other] = dict(results[same], same_state_as=same)
    path = os.path.join(a.out, "summary.json")
    old = json.load(open(path, encoding="utf-8")) if os.path.exists(path) else {}
    old.update(results)
    json.dump(old, open(path, "w", encoding="utf-8"), indent=1)
    if a.publish:
        # the published summary keeps the states published before (by other calls)
        docs_summary = os.path.join(ROOT, "docs", "results", "calibration", "summary.json")
        published = json.load(open(docs_summary, encoding="utf-8")) if os.path.exists(docs_summary) else {}
        published.update(results)
        json.dump(published, open(docs_summary, "w", encoding="utf-8"), indent=1)
        dest = os.path.join(ROOT, "input", "soils", "calibrated")
        os.makedirs(dest, exist_ok=True)
        for state in publish_standins(published, os.path.join(ROOT, "input", "soils"), dest):
            print(f"calibrate_states: {state} is not calibrated: {dest}/{state}.liggghts is its stand-in")
        # the hardpan profile of the runner's combined-tool case, from its two calibrated layers
        layers = [os.path.join(dest, f"{s}.liggghts") for s in PROFILE_LAYERS]
        if all(os.path.exists(p) for p in layers):
            with open(os.path.join(dest, "hardpan.liggghts"), "w", encoding="utf-8") as f:
                f.write(profile_fragment(os.path.join(ROOT, "input", "soils", "hardpan.liggghts"), *layers))
    print(f"calibrate_states: {path}")
    not_done = [k for k, v in results.items() if not v["calibrated"]]
    if not_done:
        print(f"calibrate_states: not calibrated: {', '.join(not_done)} (the summary says why)", file=sys.stderr)
        return 1
    return 0
