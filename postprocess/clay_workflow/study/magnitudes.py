"""How far the study's drafts are from the analytical models and the paper, and whether the bed
moved as a plate: the report's magnitudes table and figure, its bed table, and the case-by-case
comparison with an earlier study of the same matrix (before and after a change of the soil).
Each takes the finished cases ({name: summary}, findings.finished_cases)."""
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .findings import PLATE, cultivator_steps_kn, fmt, plate_share, relative_difference

# a DEM draft between half and one and a half times McKyes-Ali's (Table 2's c and phi) is of the
# analytical model's magnitude: the study report's band and the calibration's bin check's
# (scripts/shear-calibration-summary.py reads it here; docs/calibration.md)
BAND = (0.5, 1.5)
# the paper's cultivator: the draft rises by about 0.25 kN per soil state (section 3.2), on its
# model tools in its bin, which the study's scale 1 is
PAPER_CULTIVATOR_STEP_KN = 0.25


def _number(v):
    return isinstance(v, (int, float)) and math.isfinite(v)


def ratio(a, b):
    return a / b if _number(a) and _number(b) and b > 0 else None


def magnitude_rows(res):
    """Per case: (name, draft N, McKyes-Ali N, draft / McKyes-Ali, ASABE D497 scaled N,
    draft / ASABE, within BAND of McKyes-Ali: True, False or None)."""
    rows = []
    for n in sorted(res):
        s, a = res[n], res[n].get("analytical", {})
        d, m, asabe = s.get("draft_mean_N"), a.get("mckyes_ali_N"), a.get("asabe_d497_model_N")
        r = ratio(d, m)
        rows.append((n, d, m, r, asabe, ratio(d, asabe), None if r is None else BAND[0] <= r <= BAND[1]))
    return rows


def bed_rows(res):
    """Per case: (name, path mm, far field mm, far field / path, pitch deg, lift mm, moves as a
    plate: True, False or None), from the summary's 'bed_motion' (the motion fitted to the far
    field, tillage.metrics.BedMotion). Pitch: its right-handed rotation about the bin's width
    (y; positive: the top moves along +x, the travel, and the bed beyond +x goes down); lift: its
    vertical displacement at the tool's path."""
    rows = []
    for n in sorted(res):
        s = res[n]
        path, far = s.get("path_displacement_m"), s.get("background_displacement_m")
        share = ratio(far, path)
        motion = s.get("bed_motion") or {}
        rot, disp = motion.get("rotation_rad"), motion.get("displacement_at_path_m")
        pitch = math.degrees(rot[1]) if rot and _number(rot[1]) else None
        lift = 1000 * disp[2] if disp and _number(disp[2]) else None
        rows.append((n, 1000 * path if _number(path) else None, 1000 * far if _number(far) else None,
                     share, pitch, lift, None if share is None else share > PLATE))
    return rows


def plate_cases(res):
    """{case: far field / path} of the cases whose bed moved as a plate (findings.plate_share)."""
    return {n: plate_share(s) for n, s in sorted(res.items()) if plate_share(s) is not None}


def magnitude_lines(res, scale):
    """The report's magnitudes section (markdown lines, figure not included)."""
    lines = ["| case | draft N | McKyes-Ali N | draft / McKyes-Ali | ASABE D497 (scaled) N | draft / ASABE | "
             f"within {BAND[0]:g}-{BAND[1]:g} × McKyes-Ali |", "|---|---|---|---|---|---|---|"]
    rows = magnitude_rows(res)
    for n, d, m, r, asabe, ra, band in rows:
        lines.append(f"| {n} | {fmt(d)} | {fmt(m)} | {fmt(r, '{:.2f}')} | {fmt(asabe)} | {fmt(ra, '{:.2f}')} | "
                     f"{'n/a' if band is None else ('yes' if band else '**no**')} |")
    inside = [r for r in rows if r[6]]
    judged = [r for r in rows if r[6] is not None]
    lines += ["", f"{len(inside)} of {len(judged)} cases within {BAND[0]:g}-{BAND[1]:g} times McKyes-Ali (Table 2's "
              "c and φ, the tool's rake and the soil-tool friction and adhesion of the soil's fragment; "
              "docs/tillage.md, analytical drafts). ASABE D497 is the standard's draft of the full-size "
              "implement class scaled to the model tool by its working width and depth; it is a field "
              "average over soils of that texture, not of this soil state."]
    steps = cultivator_steps_kn(res, scale)
    if steps:
        lines += ["", f"The cultivator's steps between the soil states, scaled to the paper's bin by 1/s² (s = "
                  f"{scale:g}): soft-wet to friable {fmt(steps[0])} kN, friable to hard-dry {fmt(steps[1])} kN, "
                  f"{fmt(steps[0] / PAPER_CULTIVATOR_STEP_KN, '{:.3g}')} and "
                  f"{fmt(steps[1] / PAPER_CULTIVATOR_STEP_KN, '{:.3g}')} times the paper's "
                  f"{PAPER_CULTIVATOR_STEP_KN:g} kN."]
    return lines


def magnitude_plot(out_dir, res, before=None):
    """drafts_vs_mckyes_ali.png: every case's draft against McKyes-Ali's on log axes, the
    0.5-1.5 band drawn, an earlier study's cases (before, {name: summary}) as open grey
    circles; None when no case has both."""
    pts = [(n, m, d) for n, d, m, r, *_ in magnitude_rows(res) if r is not None]
    old = [(n, m, d) for n, d, m, r, *_ in magnitude_rows(before or {}) if r is not None]
    if not pts:
        return None
    lo = min(min(m, d) for _, m, d in pts + old) / 2
    hi = max(max(m, d) for _, m, d in pts + old) * 2
    fig, ax = plt.subplots(figsize=(6, 5))
    xs = [lo, hi]
    ax.fill_between(xs, [BAND[0] * x for x in xs], [BAND[1] * x for x in xs], color="tab:green", alpha=0.15,
                    label=f"{BAND[0]:g}-{BAND[1]:g} × McKyes-Ali")
    ax.plot(xs, xs, color="tab:green", lw=1, label="draft = McKyes-Ali")
    for i, (n, m, d) in enumerate(old):
        ax.plot(m, d, "o", mfc="none", color="grey", label="the earlier study" if i == 0 else None)
    for n, m, d in pts:
        ax.plot(m, d, "o", color="tab:red" if "-seed" in n else "tab:blue")
        ax.annotate(n, (m, d), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel("McKyes-Ali draft (Table 2's c, φ), N")
    ax.set_ylabel("DEM draft, mean over the steady window, N")
    ax.set_title("drafts against McKyes-Ali (seed variants red)")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    path = os.path.join(out_dir, "drafts_vs_mckyes_ali.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return os.path.basename(path)


def bed_lines(res):
    """The report's bed section (markdown lines)."""
    lines = ["| case | path mm | far field mm | far field / path | pitch ° | lift mm | moves as a plate |",
             "|---|---|---|---|---|---|---|"]
    for n, path, far, share, pitch, lift, plate in bed_rows(res):
        lines.append(f"| {n} | {fmt(path)} | {fmt(far)} | {fmt(None if share is None else 100 * share, '{:.0f} %')} | "
                     f"{fmt(pitch, '{:+.2f}')} | {fmt(lift, '{:+.1f}')} | "
                     f"{'n/a' if plate is None else ('**yes**' if plate else 'no')} |")
    plates = plate_cases(res)
    lines += ["", f"A bed moves as a plate when its far field is more than {100 * PLATE:.0f} % of the path's: the "
              "bin's walls and floor then carry part of the draft. Pitch and lift are the rotation about the "
              "bin's width and the vertical displacement at the path of the rigid motion fitted to the far "
              "field (docs/tillage.md, metrics). "
              + (f"**{len(plates)} case(s) moved as a plate**: {', '.join(sorted(plates))}; every finding that "
                 "involves one names it." if plates else "No case moved as a plate.")]
    return lines


def comparison_lines(res, before, label, res_verdicts, before_verdicts):
    """Before and after, case by case and finding by finding: the earlier study `before`
    ({name: summary}, described by `label`) beside this one. res_verdicts / before_verdicts:
    [(finding, verdict, numbers)] of each, as findings() gives them."""
    lines = [f"Before: {label}. After: this study. Differences are over the two values' mean.", "",
             "| case | draft before N | after N | change | draft / McKyes-Ali before | after | fluctuation before | "
             "after | specific draft before kPa | after kPa |", "|---|---|---|---|---|---|---|---|---|---|"]
    g = lambda s, k: s.get(k) if s else None  # noqa: E731
    for n in sorted(set(res) | set(before)):
        a, b = before.get(n), res.get(n)
        da, db = g(a, "draft_mean_N"), g(b, "draft_mean_N")
        change = (f"{fmt(100 * relative_difference(da, db), '{:+.0f}')} %, ×{fmt(db / da, '{:.2f}')}"
                  if _number(da) and _number(db) and da > 0 else "n/a")
        ma = ratio(da, (a or {}).get("analytical", {}).get("mckyes_ali_N"))
        mb = ratio(db, (b or {}).get("analytical", {}).get("mckyes_ali_N"))
        lines.append(f"| {n} | {fmt(da)} | {fmt(db)} | {change} | {fmt(ma, '{:.2f}')} | {fmt(mb, '{:.2f}')} | "
                     f"{fmt(g(a, 'draft_cv_detrended'))} | {fmt(g(b, 'draft_cv_detrended'))} | "
                     f"{fmt(g(a, 'specific_draft_kPa'))} | {fmt(g(b, 'specific_draft_kPa'))} |")
    lines += ["", "| finding | before | after |", "|---|---|---|"]
    bv = {f: v for f, v, _ in before_verdicts}
    for f, v, _ in res_verdicts:
        lines.append(f"| {f} | {bv.get(f, 'not run')} | {v} |")
    return lines
