"""Triaxial compression results (input/triaxial/): the curve of one test, its peak deviator
stress with the confining stress the cell held there, E50 and dilatancy, and the Mohr-Coulomb
envelope of several tests with standard errors. Pure functions, no plotting."""
import math
import os

from ..io.deck_io import read_csv
from .line_fit import least_squares_line


def read_curve(folder):
    """{column: list} of the test in folder (interface.CSV_COLUMNS['triaxial_raw']: axial
    strain, deviator, volumetric strain, sigma1, sigma_x, sigma_y in kPa, time);
    FileNotFoundError names the missing CSV, too few rows are a ValueError."""
    path = os.path.join(folder, "triaxial_raw.csv")
    d = read_csv(path, "triaxial_raw")
    if len(d["axial_strain"]) < 5:
        raise ValueError(f"{path}: {len(d['axial_strain'])} rows, too few for a peak")
    return d


def smoothed(eps, q, window):
    """q averaged over a centred window of axial strain (-): every row the mean of the rows
    whose strain lies within window/2 of its own (the curve's slips, a small specimen's, averaged
    out; window 0: q itself)."""
    if window <= 0:
        return list(q)
    out, lo, hi, n = [], 0, 0, len(q)
    total = 0.0
    for i in range(n):
        while hi < n and eps[hi] <= eps[i] + window / 2:
            total += q[hi]
            hi += 1
        while eps[lo] < eps[i] - window / 2:
            total -= q[lo]
            lo += 1
        out.append(total / (hi - lo))
    return out


def summarize(d, tail_fraction=0.2, peak_window=0.0):
    """The test's numbers: the peak deviator q (kPa) and the axial strain at it; sigma3 as the
    cell held it at the peak (the mean of the two lateral stresses over the rows around it,
    kPa) and sigma1 = sigma3 + q there; failed: whether the test reached its strength, its
    peak before the last tail_fraction of the test or the curve on a plateau there (its last
    tenth within 2 % of the peak of the tenth before it; a curve still rising at the end has
    not failed, its peak is a lower bound); E50, the secant modulus at half the peak (kPa); the volumetric strain at the
    peak and at the end (> 0: the specimen lost volume) and the largest compaction before
    dilation; the lateral stresses' mean relative deviation from their own mean over the test
    (how well the servo held sigma3). peak_window (axial strain, -; 0: none): every number is
    read off the deviator averaged over that window (smoothed()) instead of the raw curve."""
    eps, ev = d["axial_strain"], d["volumetric_strain"]
    q = smoothed(eps, d["deviator_kPa"], peak_window)
    sx, sy = d["sigma_x_kPa"], d["sigma_y_kPa"]
    i = max(range(len(q)), key=lambda k: q[k])
    lo, hi = max(0, i - 2), min(len(q), i + 3)
    s3 = sum(0.5 * (sx[k] + sy[k]) for k in range(lo, hi)) / (hi - lo)
    half = 0.5 * q[i]
    j = next((k for k in range(i + 1) if q[k] >= half), i)
    if j > 0 and q[j] != q[j - 1]:  # interpolate the strain at q_peak / 2
        e_half = eps[j - 1] + (half - q[j - 1]) * (eps[j] - eps[j - 1]) / (q[j] - q[j - 1])
    else:
        e_half = eps[j]
    lateral = [0.5 * (a + b) for a, b in zip(sx, sy)]
    mean_lateral = sum(lateral) / len(lateral)
    hold = (sum(abs(x - mean_lateral) for x in lateral) / len(lateral) / mean_lateral
            if mean_lateral > 0 else float("nan"))
    n10 = max(1, len(q) // 10)
    last, before = q[-n10:], q[-2 * n10:-n10] or q[-n10:]
    plateau = q[i] > 0 and (sum(last) / len(last) - sum(before) / len(before)) < 0.02 * q[i]
    return {"peak_deviator_kPa": q[i], "strain_at_peak": eps[i], "sigma3_at_peak_kPa": s3,
            "sigma1_at_peak_kPa": s3 + q[i], "failed": eps[i] < (1 - tail_fraction) * eps[-1] or plateau,
            "e50_kPa": half / e_half if e_half > 0 else float("nan"),
            "volumetric_strain_at_peak": ev[i], "volumetric_strain_end": ev[-1],
            "largest_compaction": max(ev), "sigma3_mean_kPa": mean_lateral,
            "sigma3_deviation": hold}


def fit_mohr_coulomb(sigma3, sigma1, phi_floor=False):
    """c (kPa) and phi (deg) of the envelope of the Mohr circles (sigma3, sigma1) in kPa, from
    the least-squares line sigma1 = a + b sigma3: b = tan^2(45 + phi/2), a = 2 c tan(45 + phi/2),
    so sin(phi) = (b - 1)/(b + 1) and c = a / (2 sqrt(b)). Standard errors (nan with two
    circles) from the line's, by the delta method (the covariance of a and b included); R^2.
    A slope b < 1 (strength falling with confinement) has no friction angle: a ValueError, or
    with phi_floor the least-squares line under the constraint b >= 1, which is then b = 1:
    phi = 0 and c = mean(sigma1 - sigma3)/2, the undrained strength c_u of a phi_u = 0 soil
    (its standard error that of the mean, phi's nan; "phi_at_floor" True)."""
    line = least_squares_line(sigma3, sigma1, "(sigma3, sigma1)", "confining stresses")
    n, a, b = line["n"], line["a"], line["b"]
    if b < 1 and phi_floor:
        half = [(t - x) / 2 for x, t in zip(sigma3, sigma1)]
        c = sum(half) / n
        resid = [2 * (h - c) for h in half]
        sst = sum((t - line["mean_y"]) ** 2 for t in sigma1)
        se_c = math.sqrt(sum(r * r for r in resid) / (n - 1) / n) / 2 if n > 1 else float("nan")
        return {"c_kPa": c, "phi_deg": 0.0, "c_se_kPa": se_c, "phi_se_deg": float("nan"),
                "r2": 1 - sum(r * r for r in resid) / sst if sst > 0 else 1.0,
                "intercept_kPa": 2 * c, "slope": 1.0, "phi_at_floor": True}
    if b < 1:
        raise ValueError(f"the strength falls with the confining stress (sigma1 = {a:.4g} + {b:.4g} sigma3): "
                         "no friction angle")
    phi = math.asin((b - 1) / (b + 1))
    c = a / (2 * math.sqrt(b))
    # the delta method: d phi/d b = 1/((b + 1) sqrt(b)); d c/d a = 1/(2 sqrt b), d c/d b = -a/(4 b^1.5)
    # (nan with two circles: the line's variances are)
    se_phi = math.degrees(math.sqrt(line["var_b"]) / ((b + 1) * math.sqrt(b)))
    ga, gb = 1 / (2 * math.sqrt(b)), -a / (4 * b ** 1.5)
    var_c = ga * ga * line["var_a"] + gb * gb * line["var_b"] + 2 * ga * gb * line["cov_ab"]
    se_c = math.sqrt(max(0.0, var_c)) if var_c == var_c else float("nan")
    return {"c_kPa": c, "phi_deg": math.degrees(phi), "c_se_kPa": se_c, "phi_se_deg": se_phi,
            "r2": line["r2"], "intercept_kPa": a, "slope": b, "phi_at_floor": False}


def mohr_coulomb_ucs(c_kpa, phi_deg):
    """The unconfined compressive strength of a Mohr-Coulomb material, 2 c tan(45 + phi/2), kPa."""
    return 2 * c_kpa * math.tan(math.radians(45 + phi_deg / 2))


def confined_envelope(circles):
    """The paper's c and phi: the envelope of the confined tests' circles alone, from
    [(sigma3 the cell was asked for, sigma3 at the peak, sigma1 at the peak)] in kPa (Table 2's
    tests were run at 50, 70 and 100 kPa; the unconfined test, asked for 0, is left out).
    Strengths that do not grow with sigma3 give phi = 0 and c their mean undrained strength
    (fit_mohr_coulomb's phi_floor); None when fewer than two confined circles stand at two
    confining stresses (no envelope)."""
    confined = [(s3, s1) for target, s3, s1 in circles if target > 0]
    if len(confined) < 2:
        return None
    try:
        return fit_mohr_coulomb(*zip(*confined), phi_floor=True)
    except ValueError:  # all at one sigma3
        return None


def mean_sd(xs):
    """The mean and the sample standard deviation (n - 1; nan for one value) of xs."""
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, sd
