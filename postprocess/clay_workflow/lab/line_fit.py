"""The least-squares straight line through measured points, with the variances of its
intercept and slope: the one fit under the Mohr-Coulomb envelopes of the shear box (tau
against sigma) and of the triaxial test (sigma1 against sigma3). Pure function."""
import math


def least_squares_line(x, y, points, stresses):
    """The line y = a + b x through the points (x, y): {"a", "b", "var_a", "var_b", "cov_ab"
    (nan with two points: no residual left), "r2", "n", "mean_y"}.
    `points` and `stresses` name the pairs and the x values in the errors: fewer than two
    pairs, or every x alike (no slope), are a ValueError."""
    n = len(x)
    if n < 2 or n != len(y):
        raise ValueError(f"need at least two {points} pairs, got {n} and {len(y)}")
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((s - mx) ** 2 for s in x)
    if sxx == 0:
        raise ValueError(f"the {stresses} are all equal: no friction angle")
    b = sum((s - mx) * (t - my) for s, t in zip(x, y)) / sxx
    a = my - b * mx
    resid = [t - (a + b * s) for s, t in zip(x, y)]
    sst = sum((t - my) ** 2 for t in y)
    r2 = 1 - sum(r * r for r in resid) / sst if sst > 0 else 1.0
    if n > 2:
        s2 = sum(r * r for r in resid) / (n - 2)
        var_b, var_a, cov_ab = s2 / sxx, s2 * (1.0 / n + mx * mx / sxx), -mx * s2 / sxx
    else:
        var_a = var_b = cov_ab = float("nan")
    return {"a": a, "b": b, "var_a": var_a, "var_b": var_b, "cov_ab": cov_ab, "r2": r2, "n": n, "mean_y": my}
