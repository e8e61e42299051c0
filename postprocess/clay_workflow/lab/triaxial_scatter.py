"""The packing scatter of one triaxial preparation: the numbers of several packings of the same
soil, preparation and tests (postprocess/triaxial.py with seeds 0, 1, ...; or a calibration
candidate's packings), each read off the raw curve and off the curve averaged over windows of
axial strain (triaxial.smoothed), with their mean, standard deviation and the packings a
calibration needs so that the standard error of the mean is half the tolerance of each
target (docs/calibration.md: peak 10 %, c 20 %, phi 4 deg). Pure reading, no runs."""
import csv
import json
import math
import os

from ..io.cli import Parser, UserError, refuse, run_main
from .triaxial import confined_envelope, mean_sd, mohr_coulomb_ucs
from .triaxial_cell import read_test

TOOL = "triaxial_scatter.py"
# the calibration's tolerances (joint_calibration): relative for the peak and c, degrees for phi
TOLERANCE = {"ucs_peak_kPa": ("relative", 0.10), "c_kPa": ("relative", 0.20), "phi_deg": ("absolute", 4.0)}


def sigma3_folders(run):
    """{sigma3 in kPa: folder} of a triaxial run folder (its sigma3_<kPa>/ tests)."""
    out = {}
    for name in os.listdir(run):
        if name.startswith("sigma3_") and os.path.isfile(os.path.join(run, name, "triaxial_raw.csv")):
            try:
                out[float(name[len("sigma3_"):])] = os.path.join(run, name)
            except ValueError:
                pass
    return out


def drainage(run):
    """The drainage of a triaxial run folder as its summary.json records it (postprocess/
    triaxial.py --drainage); drained where the folder has none."""
    path = os.path.join(run, "summary.json")
    if not os.path.isfile(path):
        return "drained"
    with open(path, encoding="utf-8") as f:
        return json.load(f).get("drainage", "drained")


def packing_numbers(run, window):
    """One packing's numbers with the peaks read over `window` of axial strain: the unconfined
    peak, c and phi of the confined circles (as the calibration's), the confined peaks; every
    test read as triaxial.py's analysis reads it (triaxial_cell.read_test: an undrained run's
    circles at the cell pressure)."""
    kind = drainage(run)
    s = {k: read_test(f, k * 1000, kind, window) for k, f in sorted(sigma3_folders(run).items())}
    f = confined_envelope([(k, s[k]["sigma3_at_peak_kPa"], s[k]["sigma1_at_peak_kPa"]) for k in s])
    if f is None:
        raise ValueError(f"{run}: its confined tests stand at one confining stress, no envelope")
    peak = s[0.0]["peak_deviator_kPa"]
    return {"ucs_peak_kPa": peak, "c_kPa": f["c_kPa"], "phi_deg": f["phi_deg"],
            "mohr_coulomb_over_ucs": mohr_coulomb_ucs(f["c_kPa"], f["phi_deg"]) / peak,
            "confined_peaks_kPa": {f"{k:g}": s[k]["peak_deviator_kPa"] for k in s if k > 0}}


def packings_needed(key, mean, sd):
    """The packings whose mean has a standard error of half the target's tolerance (so that a
    miss of one tolerance is two standard errors): (2 sd / tol)^2, rounded up; a relative
    tolerance is taken of the mean (near the target, where a calibration ends)."""
    kind, tol = TOLERANCE[key]
    t = tol * abs(mean) if kind == "relative" else tol
    return math.ceil(round((2 * sd / t) ** 2, 9)) if t > 0 and sd == sd else None


def scatter(runs, windows):
    """{window: {"packings": [numbers per run], key: {mean, sd, se, packings_needed}}}."""
    out = {}
    for w in windows:
        ns = [packing_numbers(r, w) for r in runs]
        entry = {"packings": ns}
        for key in ("ucs_peak_kPa", "c_kPa", "phi_deg", "mohr_coulomb_over_ucs"):
            m, sd = mean_sd([n[key] for n in ns])
            entry[key] = {"mean": m, "sd": sd, "se": sd / math.sqrt(len(ns)),
                          "packings_needed": packings_needed(key, m, sd) if key in TOLERANCE else None}
        out[f"{w:g}"] = entry
    return out


def plot(result, runs, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.3))
    windows = list(result)
    for key, ax, label in (("ucs_peak_kPa", a1, "unconfined peak, kPa"),
                           ("c_kPa", a2, "c of the confined circles, kPa"),
                           ("phi_deg", a3, "φ of the confined circles, °")):
        for i, w in enumerate(windows):
            xs = [n[key] for n in result[w]["packings"]]
            ax.plot([i] * len(xs), xs, "o", alpha=0.6, color="C0")
            m, sd = result[w][key]["mean"], result[w][key]["sd"]
            ax.errorbar([i + 0.15], [m], yerr=[sd], fmt="s", color="C3", capsize=4,
                        label="mean ± sd" if i == 0 else None)
        ax.set_xticks(range(len(windows)))
        ax.set_xticklabels(["raw" if w == "0" else f"{float(w) * 100:g} % window" for w in windows])
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    a1.legend(fontsize=8)
    fig.suptitle(f"{len(runs)} packings of one preparation: each packing (dots), the mean ± standard deviation")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def parse(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", metavar="RUN", help="triaxial run folders: packings of one preparation")
    ap.add_argument("--windows", type=float, nargs="+", default=[0.0, 0.01, 0.02],
                    help="windows of axial strain the peaks are read over, - [0, 0.03] (0: the raw curve)")
    ap.add_argument("--out", required=True, help="folder for scatter.json, scatter.csv and scatter.png")
    a = ap.parse_args(argv)
    if len(a.runs) < 2:
        refuse(TOOL, "RUN", " ".join(a.runs), "two packings at least (a scatter needs them)")
    for r in a.runs:
        if not os.path.isdir(r):
            refuse(TOOL, "RUN", r, "no such folder")
        tests = sigma3_folders(r)
        if 0.0 not in tests or len([k for k in tests if k > 0]) < 2:
            refuse(TOOL, "RUN", r, "needs sigma3_0/ and two confined sigma3_<kPa>/ tests with their triaxial_raw.csv")
    for w in a.windows:
        if not 0 <= w <= 0.03:
            refuse(TOOL, "--windows", f"{w:g}", "each window must be in [0, 0.03] of axial strain")
    if os.path.exists(a.out) and not os.path.isdir(a.out):
        refuse(TOOL, "--out", a.out, "exists and is not a folder")
    if not os.path.isdir(os.path.dirname(os.path.abspath(a.out))):
        refuse(TOOL, "--out", a.out, "its parent folder does not exist")
    return a


def main(argv=None):
    def body(argv):
        a = parse(argv)
        try:
            result = scatter(a.runs, a.windows)
        except ValueError as e:  # a curve too short, confining stresses all equal
            raise UserError(f"{TOOL}: RUN: {e}") from None
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, "scatter.json"), "w", encoding="utf-8") as f:
            json.dump({"runs": [os.path.abspath(r) for r in a.runs], "windows": result}, f, indent=1)
        with open(os.path.join(a.out, "scatter.csv"), "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["window", "run", "ucs_peak_kPa", "c_kPa", "phi_deg", "mohr_coulomb_over_ucs"])
            for win, entry in result.items():
                for r, n in zip(a.runs, entry["packings"]):
                    w.writerow([win, r, f"{n['ucs_peak_kPa']:.2f}", f"{n['c_kPa']:.2f}", f"{n['phi_deg']:.3f}",
                                f"{n['mohr_coulomb_over_ucs']:.4f}"])
        plot(result, a.runs, os.path.join(a.out, "scatter.png"))
        print("| window | packings | unconfined peak, kPa | c, kPa | φ, ° | packings for peak, c, φ |")
        print("|---|---|---|---|---|---|")
        for win, e in result.items():
            p, c, phi = e["ucs_peak_kPa"], e["c_kPa"], e["phi_deg"]
            print(f"| {'raw' if win == '0' else win} | {len(a.runs)} | {p['mean']:.0f} ± {p['sd']:.0f} | "
                  f"{c['mean']:.0f} ± {c['sd']:.0f} | {phi['mean']:.1f} ± {phi['sd']:.1f} | "
                  f"{p['packings_needed']}, {c['packings_needed']}, {phi['packings_needed']} |")
        return 0
    return run_main(TOOL, body, argv)
