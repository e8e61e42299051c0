"""The table of the time-step study (bench/timestep_study.sh): per N = t_c/dt
the draft of the chisel (mean and CV over the steady window), the UCS peak,
the wall times, and the deviation from the finest N; the run-to-run spread of
the draft from a second bin (another seed) at N = 15.

  postprocess/timestep_table.py OUT 10 15 20 30   -> OUT/timestep.csv, OUT/timestep.md
"""
import argparse
import os

from ..tillage.metrics import read_case_summary
from ..lab.ucs import read_curve, read_log, summarize
from ..io.cli import Parser, refuse, run_main

TOOL = "timestep_table"


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="the study's output folder (bench/timestep_study.sh)")
    ap.add_argument("ns", type=int, nargs="+", help="the steps per contact time N = t_c/dt, >= 5, 15 among them")
    a = ap.parse_args(argv)
    if 15 not in a.ns:
        refuse(TOOL, "ns", " ".join(map(str, a.ns)), "must include 15 (the spread's reference)")
    needs = [os.path.join(f"n{n}", "cases", "chisel-hard-dry", "summary.json") for n in a.ns] + \
        [os.path.join("ucs", f"n{n}", "ucs_raw.csv") for n in a.ns] + \
        [os.path.join("seed1-n15", "cases", "chisel-hard-dry", "summary.json")]
    for n in a.ns:
        if n < 5:
            refuse(TOOL, "ns", n, "N = t_c/dt must be >= 5")
    for need in needs:
        if not os.path.isfile(os.path.join(a.out, need)):
            refuse(TOOL, "out", a.out, f"has no {need} (a run of the study)")
    rows = []
    for n in a.ns:
        s = read_case_summary(os.path.join(a.out, f"n{n}"))
        d = os.path.join(a.out, "ucs", f"n{n}")
        u = summarize(*read_curve(d))
        rows.append({"N": n, "draft_mean_N": s["draft_mean_N"], "draft_cv": s["draft_cv"],
                     "pull_wall_s": s["wall_s"], "ucs_peak_kPa": u["peak_stress_kPa"],
                     "ucs_e50_MPa": u["secant_modulus_MPa"],
                     "ucs_wall_s": read_log(d)["wall_time_s"]})
    finest = max(rows, key=lambda r: r["N"])
    for r in rows:
        r["draft_vs_finest"] = r["draft_mean_N"] / finest["draft_mean_N"] - 1
        r["cv_vs_finest"] = r["draft_cv"] / finest["draft_cv"] - 1
        r["ucs_vs_finest"] = r["ucs_peak_kPa"] / finest["ucs_peak_kPa"] - 1
        r["e50_vs_finest"] = r["ucs_e50_MPa"] / finest["ucs_e50_MPa"] - 1
    seed = read_case_summary(os.path.join(a.out, "seed1-n15"))
    base = next(r for r in rows if r["N"] == 15)
    spread = abs(seed["draft_mean_N"] / base["draft_mean_N"] - 1)
    keys = list(rows[0])
    with open(os.path.join(a.out, "timestep.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6g}" for k in keys) + "\n")
    within = lambda r, k: abs(r[k]) <= 0.03  # noqa: E731
    lines = ["| N = t_c/dt | draft mean N | vs finest | draft CV | vs finest | UCS peak kPa | vs finest | "
             "UCS E50 MPa | vs finest | pull wall s | UCS wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['N']} | {r['draft_mean_N']:.1f} | {100 * r['draft_vs_finest']:+.1f} % | "
                     f"{r['draft_cv']:.3f} | {100 * r['cv_vs_finest']:+.1f} % | {r['ucs_peak_kPa']:.1f} | "
                     f"{100 * r['ucs_vs_finest']:+.1f} % | {r['ucs_e50_MPa']:.2f} | {100 * r['e50_vs_finest']:+.1f} % | "
                     f"{r['pull_wall_s']:.0f} | {r['ucs_wall_s']:.0f} |")
    lines.append("")
    lines.append(f"Run-to-run spread of the draft (another bin seed, N = 15): {seed['draft_mean_N']:.1f} N "
                 f"against {base['draft_mean_N']:.1f} N, {100 * spread:.1f} %; CV {seed['draft_cv']:.3f} "
                 f"against {base['draft_cv']:.3f}.")
    for key, what in (("draft_vs_finest", "draft mean"), ("ucs_vs_finest", "UCS peak"),
                      ("e50_vs_finest", "UCS E50")):
        ok = [r["N"] for r in rows if within(r, key)]
        lines.append(f"Within 3 % of the finest (N = {finest['N']}) in {what}: N = {', '.join(map(str, ok)) or 'none'}.")
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "timestep.md"), "w", encoding="utf-8").write(text)
    print(text)
    return 0
