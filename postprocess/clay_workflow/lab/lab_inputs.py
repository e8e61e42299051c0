"""The checks the lab tests' command-line tools share (shear_box.py, triaxial.py, calibrate.py,
calibrate_states.py): the MPI and job counts, the soil fragments and the executable, before
anything runs."""
import os

from ..io.cli import check_executable, refuse
from ..io.deck_io import read_fragment

# what a lab test reads of the soil fragment (clay-soil writes them)
SOIL_VARIABLES = ("clayCohesionUpperKPa", "clayFrictionAngleUpperDeg", "clayYoungsUpper", "clayDensityUpper")


def check_run_inputs(tool, a):
    """--np, --jobs, --soil (a clay-soil fragment), --params and --test-params (fragments LIGGGHTS-Clay
    can read) and --exe; a user error is a UserError naming the argument."""
    if a.np < 1:
        refuse(tool, "--np", a.np, "must be >= 1")
    if a.jobs < 1:
        refuse(tool, "--jobs", a.jobs, "must be >= 1")
    for name, path in (("--soil", a.soil), ("--params", a.params), ("--test-params", a.test_params)):
        if path is not None:
            check_fragment(tool, name, path, soil=name == "--soil")
    check_executable(tool, a.exe)


def check_fragment(tool, name, path, soil=True):
    """A fragment LIGGGHTS-Clay can read; with soil, one clay-soil wrote (the soil state's
    variables the lab tests read). Returns its (variables, properties)."""
    if not os.path.isfile(path):
        refuse(tool, name, path, "no such file")
    try:
        variables, props = read_fragment(path)
    except (ValueError, IndexError) as e:
        refuse(tool, name, path, f"not a soil fragment LIGGGHTS-Clay can read ({e})")
    missing = [k for k in SOIL_VARIABLES if k not in variables]
    if soil and missing:
        refuse(tool, name, path, f"not a clay-soil fragment: no {', '.join(missing)}")
    return variables, props

