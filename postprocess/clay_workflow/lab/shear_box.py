"""Virtual direct shear box at several normal stresses (the paper's second lab
test): prepares one specimen (input/shearbox/, the shared preparation), shears
a copy of it at every normal stress, reads peak and residual shear stress off
each curve, fits c and phi with their standard errors and draws the curves and
the Mohr-Coulomb line beside the soil state's own (Table 2).

  postprocess/shear_box.py --soil input/soils/hard-dry.liggghts --radius 0.00425 \\
      --sigma 25e3 50e3 100e3 200e3 --out out/shear/hard-dry

Resumable: a finished specimen or run (its log says 'shear box: done') is not
run again; change an input and use a new --out. Writes OUT/summary.json and
OUT/shear.png; each run lives in OUT/sigma_<kPa>/.
"""
import argparse
import concurrent.futures
import json
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .lab_inputs import check_run_inputs
from .shear import fit_mohr_coulomb, read_curve, summarize
from ..io.deck_io import read_fragment

from ..io.paths import DEFAULT_EXE, ROOT
from ..io.cli import Parser, refuse, run_main
from ..io.liggghts import finished, run_deck

TOOL = "shear_box.py"


def liggghts(args, folder, variables):
    """Runs the deck from the repository root (io.liggghts.run_deck)."""
    run_deck(args.exe, "input/shearbox/shearbox.liggghts", args.np, folder, variables, ROOT, "shear box run")


def common_variables(args):
    v = {"r": args.radius, "soil": os.path.abspath(args.soil), "vshear": args.vshear,
         "shearEnd": args.shear_end, "heightRatio": args.height_ratio, "gapRatio": args.gap_ratio}
    if args.params:
        v["params"] = os.path.abspath(args.params)
    if args.test_params:
        v["testParams"] = os.path.abspath(args.test_params)
    if args.box:
        v["L"] = args.box
    if args.compaction_stress:
        v["compactionStress"] = args.compaction_stress
    if args.density_in == "core":
        v["compactionDensityInCore"] = 1
    if args.in_box:
        v["inBox"] = 1
    if args.pour_pass:
        v["pourPass"] = args.pour_pass
    return v


def run_all(args):
    spec_dir = os.path.join(args.out, "specimen")
    if not finished(spec_dir, "shear box: trimmed to Hs") or \
            not os.path.exists(os.path.join(spec_dir, "specimen.restart")):
        print(f"shear box: preparing the specimen in {spec_dir}", flush=True)
        liggghts(args, spec_dir, dict(common_variables(args), out=os.path.abspath(spec_dir),
                                      sigmaN=args.sigma[0], shear=0))
    restart = os.path.abspath(os.path.join(spec_dir, "specimen.restart"))

    def one(sigma):
        folder = os.path.join(args.out, f"sigma_{sigma / 1000:g}")
        if finished(folder, "shear box: done"):
            return folder
        print(f"shear box: shearing at {sigma / 1000:g} kPa in {folder}", flush=True)
        liggghts(args, folder, dict(common_variables(args), out=os.path.abspath(folder),
                                    sigmaN=sigma, prepare=0, specimen=restart))
        return folder

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        return list(pool.map(one, args.sigma))


def analyse(args, folders):
    variables, _ = read_fragment(args.soil)
    c_t, phi_t = variables["clayCohesionUpperKPa"], variables["clayFrictionAngleUpperDeg"]
    runs = []
    for sigma, folder in zip(args.sigma, folders):
        s = summarize(*read_curve(folder))
        s["sigma_target_kPa"] = sigma / 1000
        runs.append(s)
    peak = fit_mohr_coulomb([r["normal_stress_kPa"] for r in runs], [r["peak_kPa"] for r in runs])
    resid = fit_mohr_coulomb([r["normal_stress_kPa"] for r in runs],
                             [r["residual_kPa"] for r in runs])
    summary = {"soil": os.path.relpath(os.path.abspath(args.soil), ROOT), "radius_m": args.radius,
               "in_box": bool(args.in_box), "box_m": args.box or 24 * args.radius, "height_ratio": args.height_ratio,
               "gap_ratio": args.gap_ratio,
               "runs": runs, "peak_fit": peak, "residual_fit": resid,
               "c_target_kPa": c_t, "phi_target_deg": phi_t,
               "c_error": peak["c_kPa"] / c_t - 1, "phi_error_deg": peak["phi_deg"] - phi_t}
    with open(os.path.join(args.out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1)
    plot(args, folders, runs, peak, c_t, phi_t)
    return summary


def plot(args, folders, runs, peak, c_t, phi_t):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for folder, r in zip(folders, runs):
        u, tau, _, _ = read_curve(folder)
        a1.plot([x * 1e3 for x in u], tau, label=f"σ_n = {r['sigma_target_kPa']:g} kPa")
    a1.set_xlabel("shear displacement, mm")
    a1.set_ylabel("shear stress, kPa")
    a1.legend(fontsize=8)
    a1.set_title("direct shear box")
    smax = 1.1 * max(r["normal_stress_kPa"] for r in runs)
    xs = [0, smax]
    a2.plot([r["normal_stress_kPa"] for r in runs], [r["peak_kPa"] for r in runs], "o", label="peak")
    a2.plot([r["normal_stress_kPa"] for r in runs], [r["residual_kPa"] for r in runs], "s",
            mfc="none", label="residual")
    def pm(se, fmt):  # no standard error from two points
        return "" if math.isnan(se) else " ± " + format(se, fmt)
    a2.plot(xs, [peak["c_kPa"] + x * math.tan(math.radians(peak["phi_deg"])) for x in xs],
            label=f"fit: c = {peak['c_kPa']:.0f}{pm(peak['c_se_kPa'], '.0f')} kPa, "
                  f"φ = {peak['phi_deg']:.1f}{pm(peak['phi_se_deg'], '.1f')}°")
    a2.plot(xs, [c_t + x * math.tan(math.radians(phi_t)) for x in xs], "--",
            label=f"soil state (Table 2): c = {c_t:.0f} kPa, φ = {phi_t:.1f}°")
    a2.set_xlabel("normal stress, kPa")
    failed = all(r.get("failed") for r in runs)
    # a box that did not fail gives the largest stress it reached, a lower bound of the strength
    a2.set_ylabel("shear stress at failure, kPa" if failed else "largest shear stress (no failure), kPa")
    a2.set_xlim(0, smax)
    a2.set_ylim(0, None)
    a2.legend(fontsize=8)
    a2.set_title("Mohr-Coulomb" if failed else "Mohr-Coulomb: lower bounds, the box did not fail")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "shear.png"), dpi=120)


def check(a):
    """Every argument and input file, before anything runs."""
    if not a.radius > 0:
        refuse(TOOL, "--radius", a.radius, "the sphere radius must be > 0 m")
    if a.box < 0 or (a.box and a.box < 20 * a.radius):
        refuse(TOOL, "--box", a.box, f"the box must be at least 10 sphere diameters across, 20 r = "
                                     f"{20 * a.radius:g} m (or 0: 24 r)")
    bad = [x for x in a.sigma if not x > 0]
    if bad:
        refuse(TOOL, "--sigma", f"{bad[0]:g}", "normal stresses must be > 0 Pa")
    if len(set(a.sigma)) < 2 or len(set(a.sigma)) != len(a.sigma):
        refuse(TOOL, "--sigma", " ".join(f"{x:g}" for x in a.sigma),
               "at least two different normal stresses, each once, are needed for c and phi")
    if not a.vshear > 0:
        refuse(TOOL, "--vshear", a.vshear, "the lower half's speed must be > 0 m/s")
    if not 0 < a.shear_end <= 0.3:
        refuse(TOOL, "--shear-end", a.shear_end, "the final displacement / box side must be in (0, 0.3]")
    if not 0.3 <= a.height_ratio <= 1.5:
        refuse(TOOL, "--height-ratio", a.height_ratio, "the specimen's height / box side must be in [0.3, 1.5]")
    if not 0.1 <= a.gap_ratio <= 1.9:
        refuse(TOOL, "--gap-ratio", a.gap_ratio, "the gap between the halves / sphere radius must be in [0.1, 1.9]")
    if a.compaction_stress < 0:
        refuse(TOOL, "--compaction-stress", a.compaction_stress, "must be >= 0 Pa (0: the shared preparation's)")
    if a.pour_pass and not 0.25 <= a.pour_pass <= 2:
        refuse(TOOL, "--pour-pass", a.pour_pass, "must be in [0.25, 2] (or 0: the deck's 0.5)")
    check_run_inputs(TOOL, a)


def main(argv=None):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0],
                formatter_class=argparse.RawDescriptionHelpFormatter,
                epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--soil", required=True, help="soil fragment (input/soils/...)")
    ap.add_argument("--params", help="fragment included after the soil (calibrated values)")
    ap.add_argument("--test-params", help="fragment the test includes, not the preparation (a reference "
                                          "packing that is prepared otherwise, input/soils/reference/)")
    ap.add_argument("--radius", type=float, required=True, help="sphere radius, m")
    ap.add_argument("--sigma", type=float, nargs="+", default=[25e3, 50e3, 100e3, 200e3],
                    help="normal stresses, Pa (default 25, 50, 100, 200 kPa)")
    ap.add_argument("--box", type=float, default=0, help="inner side of the box, m (0: 24 r)")
    ap.add_argument("--vshear", type=float, default=0.01, help="speed of the lower half, m/s")
    ap.add_argument("--shear-end", type=float, default=0.15, help="final displacement / box side")
    ap.add_argument("--height-ratio", type=float, default=0.5,
                    help="specimen height / box side, - (0.3 to 1.5; default 0.5: six sphere diameters at 24 r)")
    ap.add_argument("--gap-ratio", type=float, default=0.5,
                    help="the gap between the halves / sphere radius, - (0.1 to 1.9; default 0.5)")
    ap.add_argument("--compaction-stress", type=float, default=0,
                    help="Pa; 0: the shared preparation's (input/common/compaction.liggghts)")
    ap.add_argument("--density-in", choices=("mould", "core"), default="mould",
                    help="where the preparation measures the density it presses to (when no compaction stress "
                         "is given or carried by the fragment): mould, the whole mould as a lab weighs it "
                         "(default), or core, the specimen's core clear of the walls (docs/calibration.md)")
    ap.add_argument("--in-box", action="store_true",
                    help="prepare the specimen in the box (the mould stays, as it must for a cohesionless packing); "
                         "default: demoulded, the box built around it")
    ap.add_argument("--pour-pass", type=float, default=0,
                    help="fill height of one pouring pass / specimen height, - (0: the deck's 0.5; a cohesionless "
                         "packing needs 1)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--jobs", type=int, default=max(1, (os.cpu_count() or 1)),
                    help="runs side by side (default: one per core)")
    ap.add_argument("--exe", default=DEFAULT_EXE)

    def body(argv):
        args = ap.parse_args(argv)
        check(args)
        args.jobs = max(1, args.jobs // args.np)
        os.makedirs(args.out, exist_ok=True)
        s = analyse(args, run_all(args))
        p = s["peak_fit"]
        print(f"shear box: c = {p['c_kPa']:.1f} ± {p['c_se_kPa']:.1f} kPa (soil state {s['c_target_kPa']:g}), "
              f"phi = {p['phi_deg']:.2f} ± {p['phi_se_deg']:.2f} deg (soil state {s['phi_target_deg']:g}); "
              f"{os.path.join(args.out, 'summary.json')}")
        return 0
    return run_main(TOOL, body, argv)
