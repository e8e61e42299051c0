#!/usr/bin/env pvpython
"""Opens a tillage case in ParaView: the particle dumps as spheres coloured
by their displacement since the pull began (the dump's 'dsp' array) and the
tool dumps, as time series. Run with ParaView's pvpython:

  pvpython postprocess/paraview_case.py out/tillage/cases/chisel-hard-dry [--screenshot view.png]

or from ParaView's Python shell (Tools > Python Shell > Run Script). On a
machine without a display (ParaView opens the display twice: the server must not reset):
  xvfb-run -a -s "-noreset -screen 0 1600x1000x24" pvpython postprocess/paraview_case.py CASE --screenshot view.png
"""
import glob
import os
import re
import sys

TOOL = "paraview_case"
USAGE = "usage: pvpython postprocess/paraview_case.py CASE [--screenshot FILE.png]"


def series(folder, prefix):
    files = [f for f in glob.glob(os.path.join(folder, prefix + "_*.vtk"))
             if re.fullmatch(re.escape(prefix) + r"_\d+\.vtk", os.path.basename(f))]
    return sorted(files, key=lambda f: int(re.findall(r"(\d+)\.vtk$", f)[0]))


def user_error(message):
    """One line, exit status 2 (as the project's other tools; pvpython's Python may not have
    the project's package on its path, so this script checks its arguments by itself)."""
    print(f"{TOOL}: {message}", file=sys.stderr)
    sys.exit(2)


def arguments(argv):
    """(case folder, screenshot or None) from argv, each checked, before ParaView is loaded."""
    if argv in (["-h"], ["--help"]):
        print(USAGE + "\n" + __doc__)
        sys.exit(0)
    folder, shot, rest = None, None, list(argv)
    while rest:
        a = rest.pop(0)
        if a == "--screenshot":
            if not rest:
                user_error("--screenshot needs a FILE.png")
            shot = rest.pop(0)
            if not shot.endswith(".png") or not os.path.isdir(os.path.dirname(os.path.abspath(shot))):
                user_error(f"--screenshot = {shot}: must be a .png in an existing folder")
        elif a.startswith("-") or folder is not None:
            user_error(f"{a}: not an option or a second case ({USAGE})")
        else:
            folder = a
    if folder is None:
        user_error(f"no CASE given ({USAGE})")
    if not os.path.isdir(folder):
        user_error(f"CASE = {folder}: no such folder (a case of the runner's output, OUT/cases/<case>)")
    if not series(folder, "particles"):
        user_error(f"CASE = {folder}: no particles_*.vtk in it (the pull's VTK dumps)")
    return folder, shot


def main(argv):
    folder, shot = arguments(argv)
    from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, Glyph,
                                 GetColorTransferFunction, LegacyVTKReader, Render, ResetCamera,
                                 SaveScreenshot, Show)
    particles = series(folder, "particles")
    tool = series(folder, "tool")
    view = GetActiveViewOrCreate("RenderView")
    reader = LegacyVTKReader(FileNames=particles)
    spheres = Glyph(Input=reader, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0  # the sphere glyph has unit diameter
    spheres.GlyphMode = "All Points"
    display = Show(spheres, view)
    ColorBy(display, ("POINTS", "dsp"))
    lut = GetColorTransferFunction("dsp")
    lut.RescaleTransferFunction(0.0, 0.02)
    display.SetScalarBarVisibility(view, True)
    if tool:
        Show(LegacyVTKReader(FileNames=tool), view)
    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    # an oblique view from the side the tool came in by, z up: the furrow and
    # the heave in front of the tool are both in sight
    x0, x1, y0, y1, z0, z1 = reader.GetDataInformation().GetBounds()
    c = [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]
    size = max(x1 - x0, y1 - y0, z1 - z0)
    view.CameraFocalPoint = c
    view.CameraPosition = [c[0] - 1.2 * size, c[1] - 1.6 * size, c[2] + 1.4 * size]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera()
    Render()
    if shot:
        GetAnimationScene().AnimationTime = GetAnimationScene().EndTime
        SaveScreenshot(shot, view, ImageResolution=[1400, 800])
        print("wrote", shot)


if __name__ == "__main__":
    main(sys.argv[1:])
