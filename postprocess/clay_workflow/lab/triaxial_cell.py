"""Virtual triaxial compression tests at several confining stresses (the paper's lab test):
prepares one specimen in the cell (input/triaxial/, the shared preparation), tests a copy of
it at every sigma3 (0: unconfined), reads the peak deviator stress, E50 and the volumetric
strain off each curve, fits c and phi to the Mohr circles with their standard errors, and
draws the curves and the circles beside the soil state's own envelope (Table 2).

  postprocess/triaxial.py --soil input/soils/hard-dry.liggghts --radius 0.00425 \\
      --sigma3 0 50e3 70e3 100e3 --out out/triaxial/hard-dry

--drainage undrained shears every confined test at constant volume after its consolidation
(a consolidated-undrained test: the cell pressure sigma3 is the total stress, the lateral stress
the walls measure the effective one); the envelope of the total stresses is the one compared
with Table 2, the effective one is written beside it (docs/triaxial.md).

The cell's walls are smooth and non-adhesive by default (--walls smooth: friction and cohesion
of the wall type set to 0, as lubricated platens and a membrane aim for); --walls steel keeps
the fragment's soil-steel values. Resumable: a finished specimen or test (its log says
'triaxial: done') is not run again; change an input and use a new --out. Writes
OUT/summary.json, OUT/triaxial.csv (one row per test) and OUT/triaxial.png; each test lives in
OUT/sigma3_<kPa>/.
"""
import concurrent.futures
import json
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..io.cli import Parser, UserError, refuse, run_main
from ..io.deck_io import property_line, read_fragment
from ..io.liggghts import finished, run_deck
from ..io.paths import DEFAULT_EXE, ROOT
from .lab_inputs import check_run_inputs
from .triaxial import confined_envelope, fit_mohr_coulomb, mohr_coulomb_ucs, read_curve, summarize

TOOL = "triaxial.py"
DECK = "input/triaxial/triaxial.liggghts"
WALL_TYPE = 3  # the fragments' tool type, which the cell's walls are
# the wall pairs' properties a smooth, non-adhesive cell sets to 0
SMOOTH = ("coefficientFriction", "clayCohesion")


def active_fixes(paths):
    """{property: (fix id, matrix)} in effect after including the fragments in order (a later
    fragment's fix of a property replaces the earlier one's, as calibration candidates do)."""
    fixes = {}
    for path in paths:
        _, props = read_fragment(path)
        text = open(path, encoding="utf-8").read().replace("&\n", " ")
        for line in text.splitlines():
            w = line.split("#")[0].split()
            if len(w) > 4 and w[0] == "fix" and w[3] == "property/global" and w[4] in props:
                fixes[w[4]] = (w[1], props[w[4]])
    return fixes


def cell_fragment(paths, out):
    """Writes OUT/cell.liggghts: the fixes of SMOOTH with the wall type's row and column set to
    0 (the soil pairs as the fragments give them); returns its path."""
    fixes = active_fixes(paths)
    lines = ["# the triaxial cell's walls: smooth and non-adhesive (postprocess/triaxial.py --walls smooth)"]
    for name in SMOOTH:
        if name not in fixes:
            raise UserError(f"{TOOL}: --soil {paths[0]}: no 'fix ... property/global {name}' in the fragment")
        fix_id, matrix = fixes[name]
        if len(matrix) < WALL_TYPE:
            raise UserError(f"{TOOL}: --soil {paths[0]}: {name} has {len(matrix)} types, the cell's walls are type {WALL_TYPE}")
        m = [[0.0 if WALL_TYPE - 1 in (i, j) else v for j, v in enumerate(row)] for i, row in enumerate(matrix)]
        prefix = fix_id[:-len(name)] if fix_id.endswith(name) else fix_id
        lines.append(property_line(name, m, prefix, new_id="cell").rstrip("\n"))
    path = os.path.join(out, "cell.liggghts")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return path


def liggghts(args, folder, variables):
    """Runs the deck from the repository root (io.liggghts.run_deck)."""
    run_deck(args.exe, DECK, args.np, folder, variables, ROOT, "triaxial run")


def common_variables(args):
    v = {"r": args.radius, "soil": os.path.abspath(args.soil), "strainEnd": args.strain_end,
         "massScale": args.mass_scale, "servoLoopGain": args.servo_loop_gain, "aspect": args.aspect}
    if args.drainage == "undrained":
        v["volumeLoopGain"] = args.volume_loop_gain
    if args.params:
        v["params"] = os.path.abspath(args.params)
    if args.test_params:
        v["testParams"] = os.path.abspath(args.test_params)
    if args.cell:
        v["cell"] = os.path.abspath(args.cell)
    if args.side:
        v["B"] = args.side
    if args.strain_rate:
        v["strainRate"] = args.strain_rate
    if args.compaction_stress:
        v["compactionStress"] = args.compaction_stress
    if args.density_in == "core":
        v["compactionDensityInCore"] = 1
    if args.seed:
        v["seed"] = seed_primes(args.seed)
    return v


def is_prime(n):
    if n < 2 or n % 2 == 0:
        return n == 2
    k = 3
    while k * k <= n:
        if n % k == 0:
            return False
        k += 2
    return True


def seed_primes(k, count=20):
    """The pours' seeds of packing k > 0 (k = 0: the deck's own list): the first `count` primes
    from 50,000,000 + 1,000,000 k (LIGGGHTS' insertion seeds must be primes above 10,000). The
    deck's `variable seed index` list is then the one given on the command line."""
    out, n = [], 50_000_000 + 1_000_000 * k
    while len(out) < count:
        if is_prime(n):
            out.append(n)
        n += 1
    return out


def test_dir(out, sigma3):
    return os.path.join(out, f"sigma3_{sigma3 / 1000:g}")


def specimen_done(out):
    """Whether the run folder `out` holds a prepared specimen (its log's last line and restart)."""
    spec_dir = os.path.join(out, "specimen")
    return finished(spec_dir, "triaxial: specimen prepared") and \
        os.path.exists(os.path.join(spec_dir, "specimen.restart"))


def test_done(out, sigma3):
    """Whether the test of the run folder `out` at sigma3 (Pa) has finished."""
    return finished(test_dir(out, sigma3), "triaxial: done")


def tests_finished(out, sigma3s):
    """True when the specimen of the run folder `out` and its tests at every sigma3 (Pa) are
    done: run() then only analyses them."""
    return specimen_done(out) and all(test_done(out, s3) for s3 in sigma3s)


def run_all(args):
    spec_dir = os.path.join(args.out, "specimen")
    if not specimen_done(args.out):
        print(f"triaxial: preparing the specimen in {spec_dir}", flush=True)
        liggghts(args, spec_dir, dict(common_variables(args), out=os.path.abspath(spec_dir), test=0))
    restart = os.path.abspath(os.path.join(spec_dir, "specimen.restart"))

    def one(sigma3):
        folder = test_dir(args.out, sigma3)
        if test_done(args.out, sigma3):
            return folder
        print(f"triaxial: testing at sigma3 = {sigma3 / 1000:g} kPa in {folder}", flush=True)
        liggghts(args, folder, dict(common_variables(args), out=os.path.abspath(folder), sigma3=sigma3,
                                    prepare=0, specimen=restart,
                                    undrained=int(args.drainage == "undrained" and sigma3 > 0)))
        return folder

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        return list(pool.map(one, args.sigma3))


def read_test(folder, sigma3, drainage, peak_window):
    """One test's numbers (triaxial.summarize over `peak_window`) with its Mohr circle at the
    peak in total stresses: sigma3 (Pa) the cell was asked for, `drainage` the series'. The
    unconfined test has no walls (its lateral stress is zero by construction, its volume not
    measured); in an undrained test the walls measure the effective lateral stress, the total
    one is the cell pressure, the difference the excess pore pressure a saturated specimen
    would carry."""
    s = summarize(read_curve(folder), peak_window=peak_window)
    s["sigma3_target_kPa"] = sigma3 / 1000
    s["sigma3_effective_at_peak_kPa"] = s["sigma3_at_peak_kPa"]
    s["pore_pressure_at_peak_kPa"] = 0.0
    if sigma3 == 0:
        s["sigma3_at_peak_kPa"], s["sigma1_at_peak_kPa"] = 0.0, s["peak_deviator_kPa"]
        s["sigma3_effective_at_peak_kPa"] = 0.0
        for k in ("volumetric_strain_at_peak", "volumetric_strain_end", "largest_compaction", "sigma3_deviation"):
            s[k] = None
    elif drainage == "undrained":
        s["sigma3_at_peak_kPa"] = sigma3 / 1000
        s["sigma1_at_peak_kPa"] = sigma3 / 1000 + s["peak_deviator_kPa"]
        s["pore_pressure_at_peak_kPa"] = sigma3 / 1000 - s["sigma3_effective_at_peak_kPa"]
        s["sigma3_deviation"] = None  # sigma3 is not what the walls hold
    return s


def analyse(args, folders):
    variables, _ = read_fragment(args.soil)
    c_t, phi_t = variables["clayCohesionUpperKPa"], variables["clayFrictionAngleUpperDeg"]
    runs = [read_test(folder, sigma3, args.drainage, args.peak_window) for sigma3, folder in zip(args.sigma3, folders)]
    s3 = [r["sigma3_at_peak_kPa"] for r in runs]
    s1 = [r["sigma1_at_peak_kPa"] for r in runs]
    fit = fit_mohr_coulomb(s3, s1)
    # the effective envelope (the same as the total one in a drained series); a series whose
    # effective strength falls with the effective confinement has none
    s3e = [r["sigma3_effective_at_peak_kPa"] for r in runs]
    try:
        fit_effective = fit_mohr_coulomb(s3e, [a + r["peak_deviator_kPa"] for a, r in zip(s3e, runs)])
    except ValueError:
        fit_effective = None
    # the paper's c and phi: the confined tests' circles alone (undrained strengths that fall
    # within the packing's scatter give phi = 0 and c their mean undrained strength)
    fit_confined = confined_envelope([(r["sigma3_target_kPa"], a, b) for a, b, r in zip(s3, s1, runs)])
    ucs = next((r["peak_deviator_kPa"] for r in runs if r["sigma3_target_kPa"] == 0), None)
    mc_ucs = mohr_coulomb_ucs(fit["c_kPa"], fit["phi_deg"])
    summary = {"soil": os.path.relpath(os.path.abspath(args.soil), ROOT), "radius_m": args.radius, "seed": args.seed,
               "side_m": args.side or 24 * args.radius, "aspect": args.aspect, "walls": args.walls,
               "drainage": args.drainage, "peak_window": args.peak_window, "runs": runs, "fit": fit, "fit_effective": fit_effective,
               "fit_confined": fit_confined, "c_target_kPa": c_t, "phi_target_deg": phi_t,
               "c_error": fit["c_kPa"] / c_t - 1, "phi_error_deg": fit["phi_deg"] - phi_t,
               "ucs_peak_kPa": ucs, "mohr_coulomb_ucs_kPa": mc_ucs,
               "mohr_coulomb_over_ucs": mc_ucs / ucs if ucs else None,
               # the same check on the paper's envelope, the confined circles' (the calibration's)
               "mohr_coulomb_confined_over_ucs":
                   mohr_coulomb_ucs(fit_confined["c_kPa"], fit_confined["phi_deg"]) / ucs
                   if ucs and fit_confined else None}
    with open(os.path.join(args.out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1)
    keys = ("sigma3_target_kPa", "sigma3_at_peak_kPa", "peak_deviator_kPa", "sigma1_at_peak_kPa",
            "strain_at_peak", "failed", "e50_kPa", "volumetric_strain_at_peak", "volumetric_strain_end",
            "sigma3_deviation", "sigma3_effective_at_peak_kPa", "pore_pressure_at_peak_kPa")
    with open(os.path.join(args.out, "triaxial.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(keys) + "\n")
        for r in runs:
            f.write(",".join("" if r[k] is None else str(int(r[k])) if isinstance(r[k], bool) else f"{r[k]:.6g}"
                         for k in keys) + "\n")
    plot(args, folders, runs, fit, c_t, phi_t)
    return summary


def plot(args, folders, runs, fit, c_t, phi_t):
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2))
    for folder, r in zip(folders, runs):
        d = read_curve(folder)
        label = f"σ3 = {r['sigma3_target_kPa']:g} kPa"
        a1.plot([100 * e for e in d["axial_strain"]], d["deviator_kPa"], label=label)
        if r["sigma3_target_kPa"] > 0:  # the free specimen's volume is not measured
            a2.plot([100 * e for e in d["axial_strain"]], [100 * e for e in d["volumetric_strain"]], label=label)
    a1.set_xlabel("axial strain, %")
    a1.set_ylabel("deviator stress σ1 − σ3, kPa")
    a1.legend(fontsize=8)
    a1.set_title("triaxial compression")
    a2.set_xlabel("axial strain, %")
    a2.set_ylabel("volumetric strain, % (> 0: compaction)")
    a2.set_title("volume change")
    if args.drainage == "undrained":  # the volume is held: the lateral (effective) stress is what moves
        a2.clear()
        for folder, r in zip(folders, runs):
            if r["sigma3_target_kPa"] > 0:
                d = read_curve(folder)
                a2.plot([100 * e for e in d["axial_strain"]],
                        [0.5 * (x + y) for x, y in zip(d["sigma_x_kPa"], d["sigma_y_kPa"])],
                        label=f"σ3 = {r['sigma3_target_kPa']:g} kPa")
        a2.set_xlabel("axial strain, %")
        a2.set_ylabel("effective lateral stress σ3', kPa")
        a2.set_title("undrained: volume held")
        a2.legend(fontsize=8)
    smax = 1.05 * max(r["sigma1_at_peak_kPa"] for r in runs)
    for r in runs:
        centre, radius = 0.5 * (r["sigma1_at_peak_kPa"] + r["sigma3_at_peak_kPa"]), 0.5 * r["peak_deviator_kPa"]
        ts = [math.pi * k / 60 for k in range(61)]
        a3.plot([centre + radius * math.cos(t) for t in ts], [radius * math.sin(t) for t in ts], lw=1)
    xs = [0, smax]

    def pm(se, f):  # no standard error from two circles
        return "" if math.isnan(se) else " ± " + format(se, f)
    a3.plot(xs, [fit["c_kPa"] + x * math.tan(math.radians(fit["phi_deg"])) for x in xs],
            label=f"envelope: c = {fit['c_kPa']:.0f}{pm(fit['c_se_kPa'], '.0f')} kPa, "
                  f"φ = {fit['phi_deg']:.1f}{pm(fit['phi_se_deg'], '.1f')}°")
    a3.plot(xs, [c_t + x * math.tan(math.radians(phi_t)) for x in xs], "--",
            label=f"soil state (Table 2): c = {c_t:.0f} kPa, φ = {phi_t:.1f}°")
    a3.set_xlabel("normal stress, kPa")
    a3.set_ylabel("shear stress, kPa")
    a3.set_xlim(0, smax)
    a3.set_ylim(0, None)
    a3.set_aspect("equal", adjustable="box")
    a3.legend(fontsize=7)
    a3.set_title(("total-stress " if args.drainage == "undrained" else "")
                 + ("Mohr circles at the peak" if all(r["failed"] for r in runs)
                    else "Mohr circles (some tests did not fail: lower bounds)"))
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "triaxial.png"), dpi=120)
    plt.close(fig)


def add_specimen_arguments(ap):
    """The specimen's and its tests' arguments, which postprocess/calibrate_joint.py takes too and
    hands on to this test (checked by check() below, in both tools)."""
    ap.add_argument("--radius", type=float, required=True, help="sphere radius, m")
    ap.add_argument("--sigma3", type=float, nargs="+", default=[0.0, 50e3, 70e3, 100e3],
                    help="confining stresses, Pa (>= 0, 0: unconfined; default 0, 50, 70, 100 kPa, the paper's)")
    ap.add_argument("--strain-end", type=float, default=0.1, help="axial strain at the end, - (default 0.1)")
    ap.add_argument("--mass-scale", type=float, default=1, help="density scaling of the tests, - (1 to 100)")
    ap.add_argument("--compaction-stress", type=float, default=0,
                    help="Pa; 0: the shared preparation's (input/common/compaction.liggghts)")
    ap.add_argument("--density-in", choices=("mould", "core"), default="mould",
                    help="where the preparation measures the density it presses to (when no compaction stress is given or carried by the fragment): mould, the whole mould as a lab weighs it (default), or core, the specimen's core clear of the walls, as the bulk of a bin (docs/calibration.md)")
    ap.add_argument("--drainage", choices=("drained", "undrained"), default="drained",
                    help="drained: the side walls hold sigma3 (default); undrained: after the "
                         "consolidation they hold the cell's volume, and c and phi are fitted to the "
                         "total stresses (the cell pressure sigma3)")
    ap.add_argument("--peak-window", type=float, default=0.0,
                    help="axial strain, - [0, 0.03]: read each test's peak (and every number) off the "
                         "deviator averaged over this window of axial strain; 0: the raw curve (default)")
    ap.add_argument("--volume-loop-gain", type=float, default=0.01,
                    help="undrained: the fraction of the volume error the side walls correct per step, "
                         "- (0, 0.05]")


def parse(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0],
                formatter_class=__import__("argparse").RawDescriptionHelpFormatter,
                epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--soil", required=True, help="soil fragment (input/soils/...)")
    ap.add_argument("--params", help="fragment included after the soil (calibrated values)")
    ap.add_argument("--test-params", help="fragment the test includes, not the preparation (a reference "
                                          "packing that is prepared otherwise, input/soils/reference/)")
    add_specimen_arguments(ap)
    ap.add_argument("--side", type=float, default=0, help="side B of the square specimen, m (0: 24 r)")
    ap.add_argument("--aspect", type=float, default=2, help="height / side, - (1 to 3; the paper's 2)")
    ap.add_argument("--strain-rate", type=float, default=0,
                    help="axial strain rate, 1/s (0: the paper's 1 m/min over the specimen's height)")
    ap.add_argument("--servo-loop-gain", type=float, default=0.3,
                    help="fraction of the force error the cell's servo walls correct per step, - (0, 1]")
    ap.add_argument("--walls", choices=("smooth", "steel"), default="smooth",
                    help="the cell's walls: smooth and non-adhesive (default) or the fragment's soil-steel values")
    ap.add_argument("--seed", type=int, default=0,
                    help="packing: 0 the deck's pour seeds, K > 0 another random packing of the same "
                         "preparation (repeats that measure the packing's scatter; 0 to 1000)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per test")
    ap.add_argument("--jobs", type=int, default=max(1, (os.cpu_count() or 1)),
                    help="tests side by side (default: one per core)")
    ap.add_argument("--exe", default=DEFAULT_EXE)
    args = ap.parse_args(argv)
    check(args)
    return args


def check(a):
    """Every argument and input file, before anything runs."""
    if not a.radius > 0:
        refuse(TOOL, "--radius", a.radius, "the sphere radius must be > 0 m")
    if a.side and a.side < 20 * a.radius:
        refuse(TOOL, "--side", a.side, f"the specimen must be at least 10 sphere diameters across, "
                                       f"20 r = {20 * a.radius:g} m (or 0: 24 r)")
    if a.side < 0:
        refuse(TOOL, "--side", a.side, "must be >= 0 m (0: 24 r)")
    bad = [s for s in a.sigma3 if not s >= 0]
    if bad:
        refuse(TOOL, "--sigma3", f"{bad[0]:g}", "confining stresses must be >= 0 Pa (0: unconfined)")
    if len(set(a.sigma3)) < 2 or len(set(a.sigma3)) != len(a.sigma3):
        refuse(TOOL, "--sigma3", " ".join(f"{s:g}" for s in a.sigma3),
               "at least two different confining stresses, each once, are needed for c and phi")
    if not 0 <= a.peak_window <= 0.03:
        refuse(TOOL, "--peak-window", a.peak_window, "the window of axial strain the peak is averaged over "
                                                     "must be in [0, 0.03] (0: the raw curve)")
    if a.strain_rate < 0 or a.strain_rate > 10:
        refuse(TOOL, "--strain-rate", a.strain_rate, "must be in (0, 10] 1/s, or 0 for the paper's rate")
    if not 1 <= a.aspect <= 3:
        refuse(TOOL, "--aspect", a.aspect, "the specimen's height / side must be in [1, 3]")
    if not 0 < a.strain_end <= 0.3:
        refuse(TOOL, "--strain-end", a.strain_end, "must be in (0, 0.3]")
    if not 1 <= a.mass_scale <= 100:
        refuse(TOOL, "--mass-scale", a.mass_scale, "must be in [1, 100]")
    if not 0 < a.servo_loop_gain <= 1:
        refuse(TOOL, "--servo-loop-gain", a.servo_loop_gain, "must be in (0, 1]")
    if not 0 <= a.seed <= 1000:
        refuse(TOOL, "--seed", a.seed, "the packing's number must be in [0, 1000] (0: the deck's seeds)")
    if a.compaction_stress < 0:
        refuse(TOOL, "--compaction-stress", a.compaction_stress, "must be >= 0 Pa (0: the shared preparation's)")
    if not 0 < a.volume_loop_gain <= 0.05:
        refuse(TOOL, "--volume-loop-gain", a.volume_loop_gain, "must be in (0, 0.05]")
    check_run_inputs(TOOL, a)


def run(args, analysed=True):
    """Prepares the specimen, runs every test and analyses them (args from parse); the summary.
    The calibration on two tests (joint_calibration) runs its candidates through this.
    analysed=False runs the tests only and returns their folders: the analysis draws with
    matplotlib, which is not thread-safe, so runs side by side in threads are analysed after."""
    args.jobs = max(1, args.jobs // args.np)
    os.makedirs(args.out, exist_ok=True)
    fragments = [args.soil] + [p for p in (args.params, args.test_params) if p]
    args.cell = cell_fragment(fragments, args.out) if args.walls == "smooth" else None
    folders = run_all(args)
    return analyse(args, folders) if analysed else folders


def main(argv=None):
    def body(argv):
        args = parse(argv)
        s = run(args)
        f = s["fit"]
        print(f"triaxial: c = {f['c_kPa']:.1f} ± {f['c_se_kPa']:.1f} kPa (soil state {s['c_target_kPa']:g}), "
              f"phi = {f['phi_deg']:.2f} ± {f['phi_se_deg']:.2f} deg (soil state {s['phi_target_deg']:g}); "
              f"{os.path.join(args.out, 'summary.json')}")
        g = s["fit_confined"]
        if g and any(r["sigma3_target_kPa"] == 0 for r in s["runs"]):
            print(f"triaxial: confined tests alone: c = {g['c_kPa']:.1f} ± {g['c_se_kPa']:.1f} kPa, "
                  f"phi = {g['phi_deg']:.2f} ± {g['phi_se_deg']:.2f} deg"
                  + (" (the strength does not grow with sigma3: phi at its floor 0)" if g["phi_at_floor"] else "")
                  + (f"; 2c tan(45 + phi/2) / unconfined peak {s['mohr_coulomb_confined_over_ucs']:.2f}"
                     if s["mohr_coulomb_confined_over_ucs"] is not None else ""))
        return 0
    return run_main(TOOL, body, argv)
