"""How far a pull lifted the bed off the bin's floor: per band along the travel, the spheres
that rested on the floor in the bin as built and still rest on it in a dump of the pull, how
far those spheres rose, and how far the bed's top rose beside the tool's path.

A bonded bed whose shear strength reaches far beyond the bin (docs/tillage.md, the bin's
length) can be pried up by the tool as a plate, off the floor, instead of failing ahead of the
tool: then the draft is set by the bin's walls as much as by the soil. The disturbed area
takes the bed's own motion out (tillage.disturbed_section); this measures that motion at the
floor, where a bed lifted whole loses its support.

The reference is the bin's packing dump at the pull's start (OUT/bins/<bin>/packing.txt.dump,
named by the case's bin.txt); the dumps are the pull's particle and tool VTK files, which stay
in the output folder (they are not published). The floor is the bin's bottom plane, z = 0
(input/soilbin/soilbin.liggghts, input/tillage/pull.liggghts)."""
import argparse
import os
import re

import numpy as np

from ..io.cli import Parser, refuse, run_main
from ..lab.packing import read_dump
from ..io.vtk_io import dump_files, read_particles

TOOL = "bed_lift"

ON_FLOOR_M = 0.5e-3  # a sphere rests on the floor when its lowest point is within 0.5 mm of it (m)
BAND_M = 0.1  # the bands along the travel (m)
OUTER_SHARE = 0.5  # "beside the path": the outer half of each side, across the travel


def step_of(path):
    """The time step a dump file is named by."""
    return int(re.findall(r"(\d+)\.vtk$", path)[0])


def bin_dump(case_folder):
    """The packing dump of the bin the case was pulled through (its bin.txt names the bin)."""
    info = os.path.join(case_folder, "bin.txt")
    if not os.path.exists(info):
        raise FileNotFoundError(f"{info}: missing (the runner writes the bin folder of every case there)")
    path = os.path.join(open(info, encoding="utf-8").read().strip(), "packing.txt.dump")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: missing (the bin deck writes the bin as built there)")
    return path


def lift(ref, dump, band=BAND_M, floor=0.0):
    """Per band of 'band' m along x, for the reference (ids, radii, positions) and one dump
    (ids, positions): the band's start (m, at whole multiples of 'band'), the spheres on the
    floor in the reference and, of those, in the dump, the median rise of the reference's floor
    spheres (m), and the median rise of the reference's top spheres (the highest tenth) in the
    outer half of each side (m). Spheres of the reference that the dump lost are left out."""
    ids, radius, pos = ref
    did, dpos = dump
    if band <= 0:
        raise ValueError(f"band = {band} m: must be > 0")
    at = {int(i): k for k, i in enumerate(did)}
    keep = np.array([int(i) in at for i in ids])
    ids, radius, pos = ids[keep], radius[keep], pos[keep]
    now = dpos[[at[int(i)] for i in ids]] if len(ids) else np.zeros((0, 3))
    on0 = pos[:, 2] - radius - floor < ON_FLOOR_M
    on1 = now[:, 2] - radius - floor < ON_FLOOR_M
    rise = now[:, 2] - pos[:, 2]
    yc = 0.5 * (pos[:, 1].min() + pos[:, 1].max())
    half = 0.5 * float(np.ptp(pos[:, 1]))
    beside = np.abs(pos[:, 1] - yc) > (1.0 - OUTER_SHARE) * half
    rows = []
    x = band * np.floor(float(pos[:, 0].min()) / band)  # bands from a whole number of bands (the bin's front at 0)
    while x < pos[:, 0].max():
        b = (pos[:, 0] >= x) & (pos[:, 0] < x + band)
        top = b & beside
        if top.any():  # the highest tenth of the band's spheres beside the path
            top &= pos[:, 2] >= np.quantile(pos[top, 2], 0.9)
        rows.append((x, int((b & on0).sum()), int((b & on0 & on1).sum()),
                     float(np.median(rise[b & on0])) if (b & on0).any() else float("nan"),
                     float(np.median(rise[top])) if top.any() else float("nan")))
        x += band
    return rows


def mm(metres):
    """A length in mm to 0.1 mm, a rounding's -0.0 printed as 0.0."""
    return f"{round(1000 * metres, 1) + 0.0:.1f}"


def tool_front_x(case_folder, step):
    """The tool's foremost x (m) in its mesh dump of that step, or None without one."""
    path = os.path.join(case_folder, f"tool_{step}.vtk")
    if not os.path.exists(path):
        return None
    points, _ = read_particles(path)
    return float(points[:, 0].max()) if len(points) else None


def table(case_folder, band=BAND_M, every=False):
    """Markdown lines: the last dump's bands (every dump's with every=True)."""
    ref = read_dump(bin_dump(case_folder))
    files = dump_files(case_folder, "particles")
    if not files:
        raise FileNotFoundError(f"{case_folder}: no particles_<step>.vtk dumps (the pull writes them)")
    lines = []
    for f in files if every else files[-1:]:
        p, a = read_particles(f)
        rows = lift(ref, (a["id"], p), band)
        front = tool_front_x(case_folder, step_of(f))
        lines += ["", f"{os.path.basename(f)}" + (f", the tool's front at x = {1000 * front:.0f} mm" if front is not None else ""),
                  "", "| band x mm | on the floor, bin as built | on the floor now | floor spheres' rise mm | top beside the path: rise mm |",
                  "|---|---|---|---|---|"]
        lines += [f"| {1000 * x:.0f}-{1000 * (x + band):.0f} | {n0} | {n1} | {mm(r0)} | {mm(r1)} |"
                  for x, n0, n1, r0, r1 in rows]
    return lines


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n\n")[0],
                formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", help="a case folder of the runner's output (OUT/cases/<case>), with its dumps")
    ap.add_argument("--band", type=float, default=BAND_M, help="band length along the travel, m (> 0)")
    ap.add_argument("--every", action="store_true", help="every particle dump, not only the last")
    args = ap.parse_args(argv)
    if not args.band > 0:
        refuse(TOOL, "--band", args.band, "the band length along the travel, m, must be > 0")
    if not os.path.isdir(args.case):
        refuse(TOOL, "case", args.case, "no such folder (a case of the runner's output, OUT/cases/<case>)")
    try:
        print("\n".join(table(args.case, args.band, args.every)).lstrip("\n"))
    except (FileNotFoundError, ValueError, KeyError) as e:
        refuse(TOOL, "case", args.case, f"cannot be read: {e}")
    return 0
