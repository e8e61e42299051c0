"""Finished tillage cases made up for the report's tests: OUT/cases/<name>/ with a forces.csv
of the chosen mean draft and coefficient of variation, a summary.json as
clay_workflow.tillage.metrics.case_metrics writes it, and the 'done' marker."""
import json
import os

import numpy as np

from clay_workflow.io.interface import CSV_COLUMNS


def write_case(out, name, draft, cv, rng, specific_kPa=None):
    """One finished case TOOL-SOIL[-seedN] of mean draft `draft` N and CV `cv`."""
    folder = os.path.join(out, "cases", name)
    os.makedirs(folder)
    x = np.linspace(0, 0.5, 251)
    f = draft * (1 + cv * rng.standard_normal(x.size))
    with open(os.path.join(folder, "forces.csv"), "w") as fh:
        fh.write(",".join(CSV_COLUMNS["forces"]) + "\n")
        for i, (xi, fi) in enumerate(zip(x, f)):
            fh.write(f"{i},{xi * 30:.4g},{xi:.6g},{fi:.6g},0,0\n")
    tool, soil = name.split("-", 1)
    soil = soil.split("-seed")[0]
    if specific_kPa is None:
        specific_kPa = 1000.0 if tool != "combined" else 800.0
    json.dump({"case": name, "tool": tool, "soil": soil, "seed": int(name.split("-seed")[1]) if "-seed" in name else 0,
               "draft_mean_N": draft, "draft_std_N": cv * draft, "draft_cv": cv,
               # no trend in the made-up draft: the fluctuation about it is the CV
               "draft_cv_detrended": cv, "draft_drift": 0.0, "vertical_mean_N": 0.0,
               "lateral_mean_N": 0.0, "work_J": draft * 0.5, "disturbed_area_m2": 0.01 * draft / 10000,
               "specific_draft_kPa": specific_kPa, "particles": 40000,
               "steady_window_m": [0.2, 0.5], "mass_scale": 9.0, "path_displacement_m": 0.04, "background_displacement_m": 0.006, "wall_s": 7200.0, "ranks": [2], "bin_wall_s": 1800.0,
               "analytical": {"mckyes_2d_N": 1.0, "mckyes_ali_N": 2.0, "asabe_d497_model_N": 3.0},
               "soil_fragment": f"input/soils/calibrated/{soil}.liggghts",
               "soil_calibration": "stand-in" if soil == "soft-wet" else "calibrated"},
              open(os.path.join(folder, "summary.json"), "w"))
    for plot in ("forces.png", "loosening.png"):  # the report links them (empty here)
        open(os.path.join(folder, plot), "w").close()
    open(os.path.join(folder, "done"), "w").close()
    return folder
