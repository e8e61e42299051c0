"""Plots the cohesive-column demo: centre-of-mass height and the fraction of
particles outside the mould against time after the mould is removed, and a
side view of the final state, for the cohesive and the cohesionless column.
"""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..io.deck_io import read_csv
from ..io.cli import Parser, check_png, refuse, run_main
from ..io.vtk_io import dump_files, read_particles

TOOL = "plot_column"


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__)
    ap.add_argument("cohesive_dir", help="output folder of the cohesive column (scripts/demo-column.sh)")
    ap.add_argument("cohesionless_dir", help="output folder of the column with clayCohesion = 0")
    ap.add_argument("out_png")
    a = ap.parse_args(argv)
    for name, folder in (("cohesive_dir", a.cohesive_dir), ("cohesionless_dir", a.cohesionless_dir)):
        if not os.path.isfile(os.path.join(folder, "column.csv")):
            refuse(TOOL, name, folder, "not a column run: no column.csv (scripts/demo-column.sh writes it)")
    check_png(TOOL, "out_png", a.out_png)
    wet, dry, out = a.cohesive_dir, a.cohesionless_dir, a.out_png
    cases = [(wet, "cohesive (clayCohesion from the soil state)", "tab:brown"),
             (dry, "same soil, clayCohesion = 0", "tab:gray")]
    fig = plt.figure(figsize=(12, 7))
    ax_h = fig.add_subplot(2, 2, 1)
    ax_f = fig.add_subplot(2, 2, 2)
    summary = []
    for i, (folder, label, colour) in enumerate(cases):
        d = read_csv(os.path.join(folder, "column.csv"), "column")
        h0 = d["centre_of_mass_height_m"][0]
        ax_h.plot(d["time_s"], [h / h0 for h in d["centre_of_mass_height_m"]], color=colour,
                  label=label)
        ax_f.plot(d["time_s"], d["fraction_outside_mould"], color=colour, label=label)
        summary.append((label, d["centre_of_mass_height_m"][-1] / h0,
                        d["fraction_outside_mould"][-1]))
        files = dump_files(folder, "column")
        ax = fig.add_subplot(2, 2, 3 + i)
        if files:
            p, _ = read_particles(files[-1])
            ax.scatter(p[:, 0] * 1e3, p[:, 2] * 1e3, s=4, color=colour)
        ax.axvline(-20, ls=":", color="k")
        ax.axvline(20, ls=":", color="k")
        ax.set_xlim(-70, 70)
        ax.set_ylim(0, 60)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(f"final state: {label}\n(dotted: where the mould was)", fontsize=9)
    ax_h.set_xlabel("time after mould removal (s)")
    ax_h.set_ylabel("centre-of-mass height / initial")
    ax_h.set_ylim(0, 1.1)
    ax_h.legend(fontsize=8)
    ax_f.set_xlabel("time after mould removal (s)")
    ax_f.set_ylabel("fraction of particles outside the mould")
    ax_f.set_ylim(0, 1)
    fig.suptitle("Cohesive soil column (friable clay, model clay): stands with cohesion, "
                 "slumps without")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    for label, h, f in summary:
        print(f"{label}: centre of mass at {h:.2f} of its height, {f:.0%} of the particles "
              f"outside the mould")
    print("wrote", out)
    return 0
