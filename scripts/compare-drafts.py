#!/usr/bin/python3
"""The drafts of several pulls against their travel in one figure, with the McKyes-Ali draft
of the first case and the band 0.5-1.5 times it (the study's aim) shaded: to compare the same
tool in variants of one soil (a law option, a bin seed).

  scripts/compare-drafts.py OUT.png LABEL=CASE_DIR [LABEL=CASE_DIR ...]

CASE_DIR: a finished case folder of postprocess/tillage_runner.py (forces.csv, summary.json).
Each draft is drawn as measured (thin) and as its mean over 10 mm of travel (thick)."""
import csv
import json
import os
import sys


def fail(argument, value, allowed):
    print(f"compare-drafts.py: {argument} = {value}: {allowed}", file=sys.stderr)
    sys.exit(2)


def read_case(folder):
    with open(os.path.join(folder, "forces.csv"), encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    x = [float(r["displacement_m"]) for r in rows]
    d = [float(r["draft_N"]) for r in rows]
    summary = json.load(open(os.path.join(folder, "summary.json"), encoding="utf-8"))
    return x, d, summary


def running_mean(x, d, width):
    out, lo, total = [], 0, 0.0
    for hi in range(len(x)):
        total += d[hi]
        while x[hi] - x[lo] > width:
            total -= d[lo]
            lo += 1
        out.append(total / (hi - lo + 1))
    return out


def main(argv):
    if len(argv) < 2:
        fail("arguments", " ".join(argv) or "(none)", "usage: compare-drafts.py OUT.png LABEL=CASE_DIR ...")
    out, pairs = argv[0], argv[1:]
    if not out.endswith(".png") or not os.path.isdir(os.path.dirname(os.path.abspath(out))):
        fail("OUT", out, "must be a .png in an existing folder")
    cases = []
    for p in pairs:
        label, _, folder = p.partition("=")
        if not label or not folder:
            fail("LABEL=CASE_DIR", p, "must be a label, '=', and a case folder")
        for need in ("forces.csv", "summary.json"):
            if not os.path.exists(os.path.join(folder, need)):
                fail("CASE_DIR", folder, f"has no {need} (a finished case of postprocess/tillage_runner.py)")
        cases.append((label, folder))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ma = None
    for k, (label, folder) in enumerate(cases):
        x, d, s = read_case(folder)
        ma = ma or s["analytical"]["mckyes_ali_N"]
        colour = f"C{k}"
        mm = [1000 * v for v in x]
        ax.plot(mm, d, color=colour, lw=0.4, alpha=0.35)
        ax.plot(mm, running_mean(x, d, 0.010), color=colour, lw=1.8,
                label=f"{label}: mean {s['draft_mean_N'] / 1000:.2f} kN = {s['draft_mean_N'] / ma:.2f} × McKyes-Ali")
    ax.axhspan(0.5 * ma, 1.5 * ma, color="0.85", zorder=0, label="0.5-1.5 × McKyes-Ali")
    ax.axhline(ma, color="k", ls="--", lw=1, label=f"McKyes-Ali (Table 2's c, φ) {ma / 1000:.2f} kN")
    ax.set_xlabel("travel, mm")
    ax.set_ylabel("draft, N")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
