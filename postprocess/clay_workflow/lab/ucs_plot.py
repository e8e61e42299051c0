"""Stress-strain curves of unconfined compression runs on one plot (the
paper's Fig. 4) and a table of peak stress, strain at peak, secant modulus,
particle count and run time for each, beside the Mohr-Coulomb strength
2c tan(45 + phi/2) of the soil state.

usage: plot_ucs.py RUN_DIR [RUN_DIR ...] [--soil input/soils/hard-dry.liggghts] [--out ucs.png]
"""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..io.deck_io import read_fragment
from ..io.cli import Parser, check_png, refuse, run_main
from .ucs import read_curve, read_log, summarize

TOOL = "plot_ucs"

from ..io.paths import ROOT


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="UCS run folders (each with its ucs_raw.csv)")
    ap.add_argument("--soil", default=os.path.join(ROOT, "input", "soils", "hard-dry.liggghts"),
                    help="the soil fragment the runs used (its c, phi and q_u)")
    ap.add_argument("--out", default="ucs.png", help="the plot, a .png")
    args = ap.parse_args(argv)
    for run in args.runs:
        if not os.path.isfile(os.path.join(run, "ucs_raw.csv")):
            refuse(TOOL, "run", run, "not a UCS run folder: no ucs_raw.csv (input/ucs/ucs.liggghts writes it)")
    check_png(TOOL, "--out", args.out)
    variables = check_soil(args.soil)
    c, phi = variables["clayCohesionUpperKPa"], variables["clayFrictionAngleUpperDeg"]
    qu = variables["clayUcsUpperKPa"]  # 2 c tan(45 + phi/2), as clay-soil computed it

    fig, ax = plt.subplots(figsize=(7, 4.5))
    rows = []
    for run in args.runs:
        strain, stress = read_curve(run)
        info = read_log(run)
        s = summarize(strain, stress)
        r_mm = info["radius_m"] * 1e3 if info["radius_m"] else float("nan")
        ax.plot([e * 100 for e in strain], stress, label=f"R = {r_mm:.1f} mm ({info['particles']} particles)")
        rows.append((r_mm, s, info))
    ax.axhline(qu, ls="--", color="k", lw=1, label=f"Mohr-Coulomb 2c tan(45°+φ/2) = {qu:.0f} kPa")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (kPa)")
    ax.set_title(f"Unconfined compression, {os.path.basename(args.soil)} (c = {c:g} kPa, φ = {phi:.1f}°)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)

    print(f"| radius mm | particles | dt s | peak stress kPa | strain at peak % | secant modulus E50 MPa | "
          f"peak / Mohr-Coulomb ({qu:.0f} kPa) | run time s |")
    print("|---|---|---|---|---|---|---|---|")
    for r_mm, s, info in sorted(rows):
        print(f"| {r_mm:.1f} | {info['particles']} | {info['dt_s']:.3g} | {s['peak_stress_kPa']:.1f} | "
              f"{100 * s['strain_at_peak']:.2f} | {s['secant_modulus_MPa']:.2f} | "
              f"{s['peak_stress_kPa'] / qu:.2f} | {info['wall_time_s']:.0f} |")
    print("wrote", args.out)
    return 0


def check_soil(path):
    """The variables of a clay-soil fragment with the c, phi and q_u the plot shows."""
    try:
        variables, _ = read_fragment(path)
    except (FileNotFoundError, ValueError, IndexError) as e:
        refuse(TOOL, "--soil", path, f"not a soil fragment LIGGGHTS-Clay can read ({e})")
    missing = [k for k in ("clayCohesionUpperKPa", "clayFrictionAngleUpperDeg", "clayUcsUpperKPa")
               if k not in variables]
    if missing:
        refuse(TOOL, "--soil", path, f"not a clay-soil fragment: no {', '.join(missing)}")
    return variables
