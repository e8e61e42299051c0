"""Metrics of one tool pull (a case folder of input/tillage/pull.liggghts):
forces against displacement (the paper's Figs. 5-7 style), draft mean and
standard deviation over the steady part, work, the disturbed cross-section
from the particle displacements in the VTK dumps, specific draft, a picture
of the loosening pattern, and the analytical drafts for the same tool.

usage: tillage_metrics.py CASE_DIR TOOL SOIL [--scale S] [--travel T]

Steady window: the paper reads 200-500 mm of a 500 mm travel; here the
window is the same fraction, 40-100 % of the travel. Disturbed soil: a
particle whose displacement when the pull ends, less the far field's (the
bed's motion away from the tool's path), exceeds DISTURBED_FRACTION x the top
layer's mean diameter (8.5 mm) and three times the far field's scatter about
that motion (docs/tillage.md).
"""
import json
import math
import os
import re
import sys

import numpy as np

from ..io.cli import Parser, refuse, run_main
from ..io.paths import ROOT
from .analytical import analytical_drafts
from ..io.deck_io import calibration_status, read_bin_info, read_csv, read_pull_start
from ..io.vtk_io import dump_files, read_particles

TOOL = "tillage_metrics"

STEADY = (0.4, 1.0)
DISTURBED_FRACTION = 0.5


def read_forces(folder):
    """forces.csv of a case (pull.liggghts' columns, interface.CSV_COLUMNS) as numpy arrays."""
    return {k: np.array(v) for k, v in read_csv(os.path.join(folder, "forces.csv"), "forces").items()}


def read_case_summary(run_folder, case="chisel-hard-dry"):
    """summary.json of one case of a runner's output folder (a study's run)."""
    path = os.path.join(run_folder, "cases", case, "summary.json")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: missing (the pull did not finish)")
    return json.load(open(path, encoding="utf-8"))


def draft_trend(x, draft):
    """The draft's straight-line trend over the steady window (least squares over its rows x, m,
    and draft, N): (drift, fluctuation). drift: the trend's change across the window over the
    mean draft, -; fluctuation: the standard deviation about the trend over the mean draft, -.
    The paper's "force fluctuation" is the oscillation as the soil fails ahead of the tool; a
    draft that climbs through the window (a bonded bed the tool tilts as a plate: the half-scale
    hard-dry cultivator's rose by 110 % of its mean across the window) has a large standard
    deviation about its mean without fluctuating more (0.357 about the mean, 0.156 about the
    trend), so the fluctuation is measured about the trend."""
    if len(x) < 3 or not np.ptp(x) > 0:
        return float("nan"), float("nan")
    mean = float(draft.mean())
    slope, icept = np.polyfit(x, draft, 1)
    resid = draft - (slope * x + icept)
    if mean == 0:
        return float("nan"), float("nan")
    return float(slope * np.ptp(x) / mean), float(resid.std() / mean)


def tool_tip_x(step, start_step, x0, speed, dt):
    return x0 + speed * dt * (step - start_step)


class BedMotion:
    """The bed's own motion: displacement u(X) = c + G X of the starting position X (m)."""

    def __init__(self, c, gradient):
        self.c, self.gradient = c, gradient

    def __call__(self, X):
        return self.c + X @ self.gradient.T

    def summary(self, X):
        """For summary.json: the motion at the centroid of the positions X (the tool's
        path), m, and the rotation about the three axes, rad (the antisymmetric part of G:
        the pitch about y is what a bonded bed lifted at the tool's side shows)."""
        centre = X.mean(axis=0) if len(X) else np.zeros(3)
        w = 0.5 * (self.gradient - self.gradient.T)
        return {"displacement_at_path_m": [float(v) for v in self(centre)],
                "rotation_rad": [float(w[2, 1]), float(w[0, 2]), float(w[1, 0])]}


def bed_motion(X, u):
    """Least-squares affine fit u = c + G X to the far field's starting positions X and
    displacements u (m, rows of 3). Affine, not a translation alone: a bonded bed that the
    tool lifts pivots as a plate (the half-scale hard-dry cultivator's far field turned
    0.2 rad about y, a translation left 12 mm of scatter there, the affine fit 4.5 mm),
    and a rigid rotation is exactly affine. The far field lies on both sides of the path,
    so the fit is read inside it by interpolation across y."""
    A = np.c_[np.ones(len(X)), X]
    coef, *_ = np.linalg.lstsq(A, u, rcond=None)
    return BedMotion(coef[0], coef[1:].T)


# the far field: beyond FAR_WIDTHS working widths (and FAR_MIN_M x scale) of the path's centre
# line; where the bin has fewer than FAR_MIN_SPHERES there, its outer quarter each side
FAR_WIDTHS = 2.5
FAR_MIN_M = 0.025
FAR_MIN_SPHERES = 50
OUTER_SHARE = 0.75


def far_field(slab, y, tool_width, scale, top_diameter):
    """The slab's spheres away from the tool's path (y: across travel from the path's centre
    line, m) whose motion is the bed's own, and the rule that chose them. Beyond 2.5 working
    widths where the bin has room (the narrow tines); for a tool so wide that the bin has
    fewer than FAR_MIN_SPHERES there (the combined subsoiler, 150 mm wide in a 400 mm bin, for
    which 2.5 widths is outside the bin), the outer quarter of each side, if that is beyond the
    tool's half width and a top-layer diameter; else none. The outer quarter is inside the
    wide tool's reach in a weak soil, but the calibrated beds move there as a plate (the
    half-scale combined subsoiler's bed rose 14 mm and moved 10 mm along the travel in the
    outer quarter and in the quarter inside it alike), and without it a bed lifted whole would
    count as loosened whole."""
    ay = np.abs(y)
    far = slab & (ay > max(FAR_WIDTHS * tool_width, FAR_MIN_M * scale))
    if far.sum() >= FAR_MIN_SPHERES:
        return far, f"beyond {FAR_WIDTHS:g} working widths"
    half = 0.5 * float(np.ptp(y[slab])) if slab.any() else 0.0
    edge = OUTER_SHARE * half
    if edge <= 0.5 * tool_width + top_diameter:
        return slab & False, "none: the tool is nearly as wide as the bin"
    return slab & (ay > edge), "the outer quarter of each side"


def disturbed_section(folder, scale, tool_width, surface, x_window, timing, depth, *, top_diameter):
    """Disturbed cross-section (m^2): the particles of the steady window's slab
    that the tool moved, their volume over the slab length and the bed's solid
    fraction; plus the points for the picture.

    The displacement counted is the one while the tool passes: from the last
    dump before the tool's tip reached the slab to the last dump (by particle
    id), so that an early sag of the open face is not counted. The far field
    (the slab's particles away from the tool's path, far_field) gives the
    bed's own motion: an affine field of
    the starting position (a translation, a rotation and a uniform strain,
    fitted by least squares to the far field's displacements; see
    bed_motion) is taken out of every particle's displacement, so that a
    bonded bed lifted, tilted or shoved as a block is not counted as loosened
    (nor its motion made a threshold that no loosened sphere exceeds). A
    particle is disturbed when what is left exceeds half a top-layer diameter
    and three times the far field's median of what is left (its scatter)."""
    files = dump_files(folder, "particles")
    if not files:
        return float("nan"), None
    p, a = read_particles(files[-1])
    ref_file = files[0]
    start_step, x0, speed, dt = timing
    for f in files:
        step = int(re.findall(r"(\d+)\.vtk$", f)[0])
        if tool_tip_x(step, start_step, x0, speed, dt) < x_window[0]:
            ref_file = f
    q, b = read_particles(ref_file)
    ref = {int(i): q[k] for k, i in enumerate(b["id"])}
    # a particle missing from the reference dump has no displacement to judge:
    # it is left out of every count below and the number is reported (not
    # counted as undisturbed)
    start = np.array([ref.get(int(i), (np.nan, np.nan, np.nan)) for i in a["id"]]).reshape(-1, 3)
    move = p - start  # displacement while the tool passes, m
    dsp = np.linalg.norm(move, axis=1)
    known = np.isfinite(dsp)
    missing = int((~known).sum())
    if missing:
        print(f"tillage_metrics: {missing} particles of {os.path.basename(files[-1])} are not in "
              f"the reference dump {os.path.basename(ref_file)}; left out of the disturbed area",
              file=sys.stderr)
    r = a["radius"]
    x0w, x1w = x_window
    slab = known & (p[:, 0] >= x0w) & (p[:, 0] <= x1w) & (p[:, 2] <= surface + 0.2 * scale)
    yc = 0.5 * (float(p[:, 1].min()) + float(p[:, 1].max())) if len(p) else 0.0
    far, far_rule = far_field(slab, p[:, 1] - yc, tool_width, scale, top_diameter)
    # no far field (a tool nearly as wide as the bin): nothing to measure, NaN, not a 0 that
    # reads as a bed at rest
    background = float(np.median(dsp[far])) if far.any() else float("nan")
    # the bed's own motion, taken out below; none without a far field
    motion = bed_motion(start[far], move[far]) if far.any() else None
    rel = np.linalg.norm(move - motion(start), axis=1) if motion else dsp
    scatter = float(np.median(rel[far])) if motion else float("nan")
    # the soil the tool went through: particles of the slab that were, in the
    # reference dump, within the tool's half width and a top-layer diameter of
    # its centre line and within its working depth; their median displacement,
    # to set beside the far field's
    path = slab & (np.abs(start[:, 1] - yc) <= 0.5 * tool_width + top_diameter) & \
        (start[:, 2] >= surface - depth)
    in_path = float(np.median(dsp[path])) if path.any() else float("nan")
    threshold = max(DISTURBED_FRACTION * top_diameter, 3.0 * scatter if motion else 0.0)
    dist = slab & (rel > threshold)
    # the bed's solid fraction as it was before the tool came (positions of the reference
    # dump): a bed the tool lifted has spheres above its surface that it still holds
    below = slab & (start[:, 2] <= surface)
    width = float(np.ptp(p[:, 1])) + 2 * float(r.max()) if len(p) else 0.0
    solid = (4.0 / 3.0 * math.pi * r[below] ** 3).sum() / max((x1w - x0w) * width * surface, 1e-12)
    area = (4.0 / 3.0 * math.pi * r[dist] ** 3).sum() / max((x1w - x0w) * max(solid, 1e-3), 1e-12)
    return area, {"y": p[slab, 1], "z": p[slab, 2], "dsp": rel[slab], "threshold": threshold,
                  "solid_fraction": solid, "background_m": background,
                  "far_field_scatter_m": scatter, "far_field_rule": far_rule,
                  "bed_motion": motion.summary(start[path]) if motion else None,
                  "reference_dump": os.path.basename(ref_file),
                  "particles_not_in_reference": missing, "path_displacement_m": in_path}


def plot_forces(folder, d, name, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    x = d["displacement_m"] * 1000
    for key, label, colour in (("draft_N", "draft", "tab:red"), ("vertical_N", "vertical", "tab:blue"),
                               ("lateral_N", "lateral", "tab:green")):
        ax.plot(x, d[key], color=colour, lw=1, label=label)
    ax.axvspan(window[0] * 1000, window[1] * 1000, color="0.9", zorder=0, label="steady window")
    ax.set_xlabel("tool displacement (mm)")
    ax.set_ylabel("force on the tool (N)")
    ax.set_title(name)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "forces.png"), dpi=100)
    plt.close(fig)


def plot_loosening(folder, section, name, ycentre):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if section is None:
        return
    fig, ax = plt.subplots(figsize=(6, 3.5))
    sc = ax.scatter((section["y"] - ycentre) * 1000, section["z"] * 1000, c=section["dsp"] * 1000,
                    s=6, cmap="viridis", vmin=0, vmax=2 * section["threshold"] * 1000)
    fig.colorbar(sc, ax=ax, label=f"displacement less the bed's motion (mm)\n"
                 f"disturbed > {section['threshold'] * 1000:.1f} mm")
    ax.set_aspect("equal")
    ax.set_xlabel("across travel, y (mm)")
    ax.set_ylabel("height, z (mm)")
    ax.set_title(f"{name}: loosening pattern in the steady window", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "loosening.png"), dpi=100)
    plt.close(fig)


def case_metrics(folder, tool, soil, scale, travel, fragment=None, mesh=None):
    """The summary of one pull; fragment: the soil fragment it ran with (default
    input/soils/<soil>.liggghts), for the analytical drafts; mesh: the tool mesh it was pulled
    with when not the tool's own (meshes/tools.json: its geometry, the tool's name and class)."""
    fragment = fragment or os.path.join(ROOT, "input", "soils", f"{soil}.liggghts")
    d = read_forces(folder)
    info = read_bin_info(open(os.path.join(folder, "bin.txt"), encoding="utf-8").read().strip())  # bin.txt: from pull.liggghts
    x = d["displacement_m"]
    travel_s = travel * scale
    window = (STEADY[0] * travel_s, STEADY[1] * travel_s)
    w = (x >= window[0]) & (x <= window[1])
    draft = d["draft_N"]
    inside = x >= 0
    work = float(np.trapz(draft[inside], x[inside])) if inside.sum() > 1 else float("nan")
    tools = json.load(open(os.path.join(ROOT, "meshes", "tools.json"), encoding="utf-8"))
    t = tools[mesh or tool]
    depth = t["working_depth_m"] * scale
    width = t["working_width_m"] * scale
    surface = info["soilSurface"]
    pull = read_pull_start(folder)
    x0 = pull["pullToolStartX"]  # the tool tip's start, m (the bin's front face - 20 mm x scale)
    start_step = int(pull["pullStartStep"])
    if len(x) < 2:
        raise RuntimeError(f"{folder}/forces.csv has {len(x)} rows: the pull wrote too little to judge")
    speed = (x[-1] - x[0]) / (d["time_s"][-1] - d["time_s"][0])
    timing = (start_step, x0, speed, pull["pullDt"])
    area, section = disturbed_section(folder, scale, width, surface,
                                      (x0 + window[0], x0 + window[1]), timing, depth,
                                      top_diameter=2 * info["binTopMeanRadius"])
    threshold = section["threshold"] if section else float("nan")
    background = section["background_m"] if section else float("nan")
    mean = float(draft[w].mean()) if w.any() else float("nan")
    std = float(draft[w].std()) if w.any() else float("nan")
    drift, fluctuation = draft_trend(x[w], draft[w])
    analytic = analytical_drafts(tool, t, fragment, scale, speed)
    summary = {
        "case": f"{tool}-{soil}", "tool": tool, "tool_mesh": mesh or tool, "soil": soil, "scale": scale,
        "travel_m": travel_s, "steady_window_m": list(window), "rows": int(len(x)),
        "dt_s": pull["pullDt"],
        "mass_scale": pull["pullMassScale"],  # density scaling of the pull
        "draft_mean_N": mean, "draft_std_N": std,
        "draft_cv": std / mean if mean and math.isfinite(mean) and mean != 0 else float("nan"),
        # the standard deviation about the straight-line trend over the window, and the trend's
        # change across it, both over the mean draft (draft_trend)
        "draft_cv_detrended": fluctuation, "draft_drift": drift,
        "vertical_mean_N": float(d["vertical_N"][w].mean()) if w.any() else float("nan"),
        "lateral_mean_N": float(d["lateral_N"][w].mean()) if w.any() else float("nan"),
        "work_J": work, "disturbed_area_m2": area,
        "specific_draft_kPa": mean / area / 1000 if area and area > 0 else float("nan"),
        "disturbed_threshold_m": threshold, "background_displacement_m": background,
        # the bed's own motion fitted to the far field and taken out before the threshold
        # (bed_motion; None where there is no far field), and the far field's median
        # displacement less that motion (m; NaN where there is no far field)
        "bed_motion": section["bed_motion"] if section else None,
        "far_field_scatter_m": section["far_field_scatter_m"] if section else float("nan"),
        "far_field_rule": section["far_field_rule"] if section else None,
        "particles_not_in_reference_dump": section["particles_not_in_reference"] if section else None,
        # median displacement of the slab's particles in the tool's path, m
        "path_displacement_m": section["path_displacement_m"] if section else float("nan"),
        "working_depth_m": depth, "working_width_m": width,
        "particles": int(info["binParticles"]), "analytical": analytic,
        # the soil fragment and whether it is calibrated, a stand-in or uncalibrated
        "soil_fragment": os.path.relpath(fragment, ROOT), "soil_calibration": calibration_status(fragment),
    }
    plot_forces(folder, d, f"{tool} in {soil} (scale {scale:g})", window)
    plot_loosening(folder, section, f"{tool} in {soil}", pull["pullToolY"])
    return summary


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description="The metrics of one pull (summary.json's contents) as JSON.")
    ap.add_argument("case", help="a case folder of the runner's output (OUT/cases/<case>)")
    ap.add_argument("tool", help="the tool pulled (meshes/tools.json)")
    ap.add_argument("soil", help="the soil state (input/soils/SOIL.liggghts unless --fragment)")
    ap.add_argument("--scale", type=float, default=1.0, help="bin and tool scale, in (0, 1]")
    ap.add_argument("--travel", type=float, default=0.5, help="travel at scale 1, m, > 0")
    ap.add_argument("--fragment", help="the soil fragment the pull ran with (default: input/soils/SOIL.liggghts)")
    a = ap.parse_args(argv)
    tools = json.load(open(os.path.join(ROOT, "meshes", "tools.json"), encoding="utf-8"))
    if a.tool not in tools:
        refuse(TOOL, "tool", a.tool, f"unknown tool (meshes/tools.json: {', '.join(tools)})")
    if not (0 < a.scale <= 1):
        refuse(TOOL, "--scale", a.scale, "the bin and tool scale must be in (0, 1]")
    if not a.travel > 0:
        refuse(TOOL, "--travel", a.travel, "the travel at scale 1, m, must be > 0")
    fragment = a.fragment or os.path.join(ROOT, "input", "soils", f"{a.soil}.liggghts")
    if not os.path.isfile(fragment):
        refuse(TOOL, "--fragment" if a.fragment else "soil", a.fragment or a.soil,
               f"no soil fragment {fragment}")
    for name in ("bin.txt", "pull_start.liggghts"):
        if not os.path.isfile(os.path.join(a.case, name)):
            refuse(TOOL, "case", a.case, f"not a pull's case folder: no {name} (tillage_runner.py writes them)")
    try:
        s = case_metrics(a.case, a.tool, a.soil, a.scale, a.travel, a.fragment)
    except (FileNotFoundError, ValueError, RuntimeError, KeyError) as e:
        refuse(TOOL, "case", a.case, f"cannot be read: {e}")
    print(json.dumps(s, indent=1))
    return 0
