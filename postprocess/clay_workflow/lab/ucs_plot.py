"""Stress-strain curves of unconfined compression runs on one plot (the
paper's Fig. 4) and a table of peak stress, strain at peak, secant modulus,
particle count and run time for each, beside the Mohr-Coulomb strength
2c tan(45 + phi/2) of the soil state.

usage: plot_ucs.py RUN_DIR [RUN_DIR ...] [--soil input/soils/hard-dry.liggghts] [--out ucs.png]
"""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..io.deck_io import read_fragment
from .ucs import read_curve, read_log, summarize

from ..io.paths import ROOT


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--soil", default=os.path.join(ROOT, "input", "soils", "hard-dry.liggghts"))
    ap.add_argument("--out", default="ucs.png")
    args = ap.parse_args()
    variables, _ = read_fragment(args.soil)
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
