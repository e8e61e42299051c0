"""postprocess/paraview_case.py, run by Debian's pvpython offscreen on a tiny
case, writes a picture that shows the spheres coloured by their displacement
and the tool, not a blank view.

usage: paraview_case_check.py LIGGGHTS_CLAY
The tiny case (tests/paraview/tiny_case.liggghts) is dumped by LIGGGHTS itself,
in the formats the pull deck writes. Debian's ParaView renders through X: the
test starts its own Xvfb server for the run and stops it afterwards
(clay_workflow.tillage.paraview_render, which the runner's --pictures uses too).
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import matplotlib.image

from clay_workflow.tillage.paraview_render import RenderError, case_picture

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def fail(msg):
    sys.exit("FAIL: " + msg)


def main():
    exe = sys.argv[1]
    tmp = tempfile.mkdtemp(prefix="clay-paraview-")
    run = subprocess.run([exe, "-in", "tests/paraview/tiny_case.liggghts", "-var", "out", tmp,
                          "-log", os.path.join(tmp, "log.lammps")], cwd=ROOT,
                         capture_output=True, text=True)
    if run.returncode != 0:
        fail("the tiny case did not run:\n" + run.stdout[-2000:] + run.stderr[-2000:])
    if not glob.glob(os.path.join(tmp, "particles_*.vtk")) or not glob.glob(os.path.join(tmp, "tool_*.vtk")):
        fail("the tiny case wrote no particle or tool dumps")
    shot = os.path.join(tmp, "view.png")
    try:
        case_picture(tmp, shot)
    except RenderError as e:
        fail(str(e))
    img = matplotlib.image.imread(shot)[:, :, :3]
    background = img[2, 2]
    differs = np.any(np.abs(img - background) > 0.05, axis=2)
    share = differs.mean()
    print(f"picture {img.shape[1]} x {img.shape[0]}, {100 * share:.1f} % of it not background")
    if share < 0.10:
        fail(f"the picture is blank: only {100 * share:.1f} % of it differs from the background")
    # colour shares among the spheres: the scalar bar (bottom right) is left out,
    # it is red and blue whatever the spheres are
    h, w = differs.shape
    spheres = np.ones((h, w), bool)
    spheres[int(0.6 * h):, int(0.67 * w):] = False
    r, g, b = img[..., 0][spheres], img[..., 1][spheres], img[..., 2][spheres]
    red = np.mean((r > 0.45) & (r > 2 * g) & (r > 2 * b))
    blue = np.mean((b > 0.4) & (b > 1.6 * r))  # the grey-blue background has b = 1.3 r
    print(f"red (large displacement) {100 * red:.1f} %, blue (small) {100 * blue:.1f} % of the view")
    if red < 0.01 or blue < 0.01:
        fail("the spheres are not coloured by their displacement across its range (red and blue)")
    shutil.rmtree(tmp)
    print("PASS")


if __name__ == "__main__":
    main()
