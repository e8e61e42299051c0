#!/usr/bin/env pvpython
"""Opens a tillage case in ParaView: the particle dumps as spheres coloured
by their displacement since the pull began (the dump's 'dsp' array) and the
tool dumps, as time series. Run with ParaView's pvpython:

  pvpython postprocess/paraview_case.py out/tillage/cases/chisel-hard-dry [--screenshot view.png]

or from ParaView's Python shell (Tools > Python Shell > Run Script). On a
machine without a display: xvfb-run -a pvpython postprocess/paraview_case.py CASE --screenshot view.png
"""
import glob
import os
import re
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, Glyph,  # noqa: E402
                             GetColorTransferFunction, LegacyVTKReader, Render, ResetCamera,
                             SaveScreenshot, Show)


def series(folder, prefix):
    files = [f for f in glob.glob(os.path.join(folder, prefix + "_*.vtk"))
             if re.fullmatch(re.escape(prefix) + r"_\d+\.vtk", os.path.basename(f))]
    return sorted(files, key=lambda f: int(re.findall(r"(\d+)\.vtk$", f)[0]))


def main(argv):
    if not argv:
        sys.exit(__doc__)
    folder = argv[0]
    shot = argv[argv.index("--screenshot") + 1] if "--screenshot" in argv else None
    particles = series(folder, "particles")
    tool = series(folder, "tool")
    if not particles:
        sys.exit(f"no particles_*.vtk in {folder}")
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
