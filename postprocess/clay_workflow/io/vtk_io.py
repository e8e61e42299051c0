"""Reads LIGGGHTS 'dump custom/vtk' particle files (legacy VTK polydata)."""
import glob
import os
import re

import numpy as np


def dump_files(folder, prefix):
    """The particle dumps prefix_<step>.vtk of a folder, in step order (bounding boxes skipped)."""
    files = [f for f in glob.glob(os.path.join(folder, prefix + "_*.vtk"))
             if re.fullmatch(re.escape(prefix) + r"_\d+\.vtk", os.path.basename(f))]
    return sorted(files, key=lambda f: int(re.findall(r"(\d+)\.vtk$", f)[0]))


def read_particles(path):
    """Returns (points Nx3, {array name: numpy array}) of one dump. Safe from threads (the
    runner computes cases' metrics side by side): the reader comes from its own module, not
    from the 'vtk' package, whose attributes are filled in by its first import and are missing
    for a second thread that imports it meanwhile."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    reader = vtkPolyDataReader()
    reader.SetFileName(path)
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.Update()
    data = reader.GetOutput()
    if data.GetPoints() is None:
        return np.zeros((0, 3)), {}
    points = vtk_to_numpy(data.GetPoints().GetData())
    arrays = {}
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        arrays[pd.GetArrayName(i)] = vtk_to_numpy(pd.GetArray(i))
    return points, arrays
