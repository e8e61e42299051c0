"""Direct shear box results (input/shearbox/): the curve of one run, its peak
and residual shear stress, and the Mohr-Coulomb fit over several normal
stresses. Pure functions, no plotting."""
import math
import os

from ..io.deck_io import read_csv
from .line_fit import least_squares_line


def read_curve(folder):
    """(displacement m, shear stress kPa, normal stress kPa, specimen top m) of
    the run in folder; FileNotFoundError names the missing CSV."""
    path = os.path.join(folder, "shear_raw.csv")
    d = read_csv(path, "shear_raw")
    u, tau, sig, top = (d[k] for k in ("shear_displacement_m", "shear_stress_kPa", "normal_stress_kPa",
                                       "specimen_top_m"))
    if len(u) < 5:
        raise ValueError(f"{path}: {len(u)} rows, too few for a peak and a residual")
    return u, tau, sig, top


def summarize(u, tau, sig, top, residual_fraction=0.2):
    """Peak shear stress (kPa) and the displacement at it, the residual shear
    stress (the mean over the last residual_fraction of the displacement), the
    mean normal stress (kPa) and the vertical displacement of the top at the
    end (m, > 0: dilation). failed: whether the peak lies before the last
    residual_fraction of the test; a curve still rising at the end has not failed, its
    "peak" is a lower bound of the strength."""
    i = max(range(len(tau)), key=lambda k: tau[k])
    u_end = u[-1]
    tail = [t for x, t in zip(u, tau) if x >= (1 - residual_fraction) * u_end]
    return {"peak_kPa": tau[i], "displacement_at_peak_m": u[i],
            "failed": u[i] < (1 - residual_fraction) * u_end,
            "residual_kPa": sum(tail) / len(tail),
            "normal_stress_kPa": sum(sig) / len(sig),
            "dilation_m": top[-1] - top[0]}


def fit_mohr_coulomb(sigma, tau):
    """Least-squares line tau = c + sigma tan(phi) through (sigma, tau) in kPa.
    Returns c (kPa), phi (deg) and their standard errors (nan with fewer than
    three points), and R^2."""
    line = least_squares_line(sigma, tau, "(sigma, tau)", "normal stresses")
    c, slope = line["a"], line["b"]
    se_c = math.sqrt(line["var_a"])
    # phi = atan(slope): d phi / d slope = 1/(1 + slope^2)
    se_phi = math.degrees(math.sqrt(line["var_b"]) / (1 + slope * slope))
    return {"c_kPa": c, "phi_deg": math.degrees(math.atan(slope)), "c_se_kPa": se_c,
            "phi_se_deg": se_phi, "r2": line["r2"]}
