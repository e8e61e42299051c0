"""The table of the density-scaling study (bench/mass_scale_study.sh): per
factor F (densities x F, gravity / F) the chisel's draft (mean and CV over
the steady window) in two bins of different seeds, the UCS peak and secant
modulus E50, the time steps and wall times, each against F = 1.

  postprocess/mass_scale_table.py OUT 1 4 16   -> OUT/mass_scale.csv, OUT/mass_scale.md,
                                                 OUT/mass_scale.png (draft and UCS curves)
"""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..tillage.metrics import read_case_summary, read_forces
from ..lab.ucs import read_curve, read_log, summarize
from ..io.cli import Parser, refuse, run_main

TOOL = "mass_scale_table"


def plot(out, factors):
    """Draft against travel per factor, one panel per bin seed, and the UCS
    stress-strain curves per factor: the curves the table condenses."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for seed, ax in zip((0, 1), axes[:2]):
        for f in factors:
            d = read_forces(os.path.join(out, f"seed{seed}-f{f:g}", "cases", "chisel-hard-dry"))
            ax.plot(1000 * d["displacement_m"], d["draft_N"] / 1000, lw=0.8, label=f"F = {f:g}")
        ax.set_xlabel("travel, mm (bin scale 0.5)")
        ax.set_ylabel("draft, kN")
        ax.set_title(f"chisel, hard-dry, bin seed {seed}")
        ax.legend()
    for f in factors:
        strain, stress = read_curve(os.path.join(out, "ucs", f"f{f:g}"))
        axes[2].plot([100 * e for e in strain], stress, lw=1, label=f"F = {f:g}")
    axes[2].set_xlabel("axial strain, %")
    axes[2].set_ylabel("axial stress, kPa")
    axes[2].set_title("UCS, r = 4.25 mm, 100 x 200 mm")
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "mass_scale.png"), dpi=110)


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="the study's output folder (bench/mass_scale_study.sh)")
    ap.add_argument("factors", type=float, nargs="+", help="the density factors F, in [1, 100], 1 among them")
    a = ap.parse_args(argv)
    if 1.0 not in a.factors:
        refuse(TOOL, "factors", " ".join(f"{f:g}" for f in a.factors), "must include 1 (the reference)")
    for f in a.factors:
        if not (1 <= f <= 100):
            refuse(TOOL, "factors", f, "a density factor F, -, must be in [1, 100]")
        for need in (os.path.join(a.out, f"seed{s}-f{f:g}", "cases", "chisel-hard-dry", "summary.json") for s in (0, 1)):
            if not os.path.isfile(need):
                refuse(TOOL, "out", a.out, f"has no {os.path.relpath(need, a.out)} (the study's pull at F = {f:g})")
        if not os.path.isfile(os.path.join(a.out, "ucs", f"f{f:g}", "ucs_raw.csv")):
            refuse(TOOL, "out", a.out, f"has no ucs/f{f:g}/ucs_raw.csv (the study's UCS test at F = {f:g})")
    rows = []
    for f in a.factors:
        tag = f"{f:g}"
        s0 = read_case_summary(os.path.join(a.out, f"seed0-f{tag}"))
        s1 = read_case_summary(os.path.join(a.out, f"seed1-f{tag}"))
        for s in (s0, s1):
            if abs(s["mass_scale"] - f) > 1e-9:
                raise RuntimeError(f"{s['case']}: pulled at mass scale {s['mass_scale']}, not {f:g}")
        d = os.path.join(a.out, "ucs", f"f{tag}")
        u = summarize(*read_curve(d))
        rows.append({"F": f, "dt_s": s0["dt_s"],
                     "draft_seed0_N": s0["draft_mean_N"], "draft_seed1_N": s1["draft_mean_N"],
                     "cv_seed0": s0["draft_cv"], "cv_seed1": s1["draft_cv"],
                     "pull_wall_s": s0["wall_s"], "ucs_peak_kPa": u["peak_stress_kPa"],
                     "ucs_e50_MPa": u["secant_modulus_MPa"], "ucs_wall_s": read_log(d)["wall_time_s"]})
    base = next(r for r in rows if r["F"] == 1)
    for r in rows:
        for k in ("draft_seed0_N", "draft_seed1_N", "ucs_peak_kPa", "ucs_e50_MPa"):
            r[k.replace("_N", "").replace("_kPa", "").replace("_MPa", "") + "_vs_1"] = r[k] / base[k] - 1
    keys = list(rows[0])
    with open(os.path.join(a.out, "mass_scale.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6g}" for k in keys) + "\n")
    spread = abs(base["draft_seed1_N"] / base["draft_seed0_N"] - 1)
    lines = ["| F | dt µs | draft seed 0 N | vs F=1 | draft seed 1 N | vs F=1 | CV seed 0 / 1 | "
             "UCS peak kPa | vs F=1 | UCS E50 MPa | vs F=1 | pull wall s | UCS wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['F']:g} | {r['dt_s'] * 1e6:.2f} | {r['draft_seed0_N']:.1f} | "
                     f"{100 * r['draft_seed0_vs_1']:+.1f} % | {r['draft_seed1_N']:.1f} | "
                     f"{100 * r['draft_seed1_vs_1']:+.1f} % | {r['cv_seed0']:.3f} / {r['cv_seed1']:.3f} | "
                     f"{r['ucs_peak_kPa']:.1f} | {100 * r['ucs_peak_vs_1']:+.1f} % | {r['ucs_e50_MPa']:.2f} | "
                     f"{100 * r['ucs_e50_vs_1']:+.1f} % | {r['pull_wall_s']:.0f} | {r['ucs_wall_s']:.0f} |")
    lines.append("")
    lines.append(f"Run-to-run spread of the draft at F = 1 (seed 1 against seed 0): {100 * spread:.1f} %.")
    for r in rows:
        if r["F"] == 1:
            continue
        worst = max(abs(r["draft_seed0_vs_1"]), abs(r["draft_seed1_vs_1"]))
        lines.append(f"F = {r['F']:g}: draft moves by at most {100 * worst:.1f} % "
                     f"({'within' if worst <= spread else 'beyond'} the spread), "
                     f"UCS peak {100 * r['ucs_peak_vs_1']:+.1f} %, E50 {100 * r['ucs_e50_vs_1']:+.1f} %.")
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "mass_scale.md"), "w", encoding="utf-8").write(text)
    plot(a.out, a.factors)
    print(text)
    return 0
