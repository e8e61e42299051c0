"""The study report's figures in the paper's form: draft against displacement for
the cultivator in the three soils (its Fig. 5), chisel and knife in hard-dry soil
(Fig. 6), the combined subsoiler in hard-dry soil and in the hardpan profile
(Fig. 7); and the work and specific draft per tool. Each takes the finished cases
({name: summary}) and the output folder, and returns the PNG's file name, or None
when none of its cases has finished."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..tillage.metrics import read_forces

# figure file, title, the cases it shows (a seed variant TOOL-SOIL-seedN joins its case, dashed)
FIGURES = (("fig5_cultivator.png", "Cultivator in the three soil states (paper Fig. 5)",
            ("cultivator-soft-wet", "cultivator-friable", "cultivator-hard-dry")),
           ("fig6_chisel_knife.png", "Chisel and knife subsoilers in hard-dry soil (paper Fig. 6)",
            ("chisel-hard-dry", "knife-hard-dry")),
           ("fig7_combined.png", "Combined subsoiler, hard-dry soil and hardpan profile (paper Fig. 7)",
            ("combined-hard-dry", "combined-hardpan")))


def _variants(res, base):
    """The case and its seed variants, finished ones only, the base first."""
    names = [n for n in res if n == base or n.startswith(base + "-seed")]
    return sorted(names, key=lambda n: (n != base, n))


def draft_figure(out_dir, res, filename, title, cases):
    shown = [(b, n) for b in cases for n in _variants(res, b)]
    if not shown:
        return None
    fig, ax = plt.subplots(figsize=(7, 4))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, base in enumerate(cases):
        for n in _variants(res, base):
            d = read_forces(os.path.join(out_dir, "cases", n))
            s = res[n]
            label = f"{n}: mean {s['draft_mean_N'] / 1000:.2f} kN, CV {s['draft_cv']:.2f}"
            ax.plot(d["displacement_m"] * 1000, d["draft_N"] / 1000, lw=0.9, color=colours[i % len(colours)],
                    ls="-" if n == base else "--", label=label)
    lo, hi = res[shown[0][1]]["steady_window_m"]
    ax.axvspan(lo * 1000, hi * 1000, color="0.92", zorder=0, label="steady window")
    ax.set_xlabel("tool displacement (mm, at the bin's scale)")
    ax.set_ylabel("draft (kN)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, filename), dpi=110)
    plt.close(fig)
    return filename


def energy_figure(out_dir, res):
    """Work over the travel and specific draft (draft over the disturbed area) per case."""
    names = sorted(res)
    if not names:
        return None
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    x = range(len(names))
    a1.bar(list(x), [res[n]["work_J"] / 1000 for n in names], color="tab:brown")
    a1.set_ylabel("work over the travel (kJ)")
    a2.bar(list(x), [res[n]["specific_draft_kPa"] for n in names], color="tab:olive")
    a2.set_ylabel("specific draft (kPa: draft / disturbed area)")
    for a in (a1, a2):
        a.set_xticks(list(x))
        a.set_xticklabels(names, rotation=35, ha="right", fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "energy.png"), dpi=110)
    plt.close(fig)
    return "energy.png"


def study_figures(out_dir, res):
    """Every figure of the report that has a finished case, as (title, file name)."""
    figs = [(t, draft_figure(out_dir, res, f, t, c)) for f, t, c in FIGURES]
    figs.append(("Work and specific draft per case", energy_figure(out_dir, res)))
    return [(t, f) for t, f in figs if f]
