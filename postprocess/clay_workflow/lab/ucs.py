"""Reads one unconfined-compression run (input/ucs/ucs.liggghts output) and
computes its summary: peak stress, strain at peak, secant modulus at half
the peak, particle count, time step, run time."""
import os
import re

from ..io.deck_io import read_csv


def read_curve(folder):
    """(strain, stress_kPa) lists from ucs_raw.csv, the strain counted from the
    platen's first contact with the specimen (the last record without force):
    the top of a specimen of spheres is rough, so its height H0 from the
    highest particle overstates the height the platen meets."""
    d = read_csv(os.path.join(folder, "ucs_raw.csv"), "ucs_raw")
    raw = list(zip(d["axial_strain"], d["axial_stress_kPa"]))
    touch = next((k for k, (_, s) in enumerate(raw) if s > 0), None)
    if touch is None:
        return [], []
    e0 = raw[touch - 1][0] if touch > 0 else raw[0][0]
    strain = [(e - e0) / (1 - e0) for e, _ in raw[max(touch - 1, 0):]]
    stress = [s for _, s in raw[max(touch - 1, 0):]]
    return strain, stress


def read_log(folder):
    """Particle count, radius, dt, H0 and wall time from log.lammps."""
    info = {"particles": None, "radius_m": None, "dt_s": None, "H0_m": None, "wall_time_s": 0.0}
    path = os.path.join(folder, "log.lammps")
    if not os.path.exists(path):
        return info
    for line in open(path, errors="replace", encoding="utf-8"):
        m = re.search(r"UCS: specimen height H0 = (\S+) m, (\d+) particles, dt = (\S+) s", line)
        if m:
            info["H0_m"], info["particles"], info["dt_s"] = float(m.group(1)), int(m.group(2)), float(m.group(3))
        m = re.search(r"UCS: done, .* radius (\S+) m", line)
        if m:
            info["radius_m"] = float(m.group(1))
        m = re.match(r"Loop time of (\S+) on", line)
        if m:
            info["wall_time_s"] += float(m.group(1))
    return info


def summarize(strain, stress, tail=0.1):
    """Peak stress (kPa), strain at peak, secant modulus at half the peak (MPa), and whether
    the specimen failed: its peak lies before the last `tail` of the test's strain; a curve
    still rising at its end has not failed, and its "peak" is a lower bound of the strength.
    strain_step: the strain between the last two records (how close to its nominal end a
    test's last record can fall)."""
    if not stress:
        return {"peak_stress_kPa": float("nan"), "strain_at_peak": float("nan"),
                "secant_modulus_MPa": float("nan"), "failed": False, "strain_end": float("nan"),
                "strain_step": float("nan")}
    i = max(range(len(stress)), key=lambda k: stress[k])
    peak = stress[i]
    half = peak / 2
    e50 = float("nan")
    for k in range(1, i + 1):  # first crossing of half the peak, interpolated
        if stress[k] >= half > stress[k - 1]:
            e = strain[k - 1] + (half - stress[k - 1]) * (strain[k] - strain[k - 1]) / (stress[k] - stress[k - 1])
            e50 = half / e / 1000.0 if e > 0 else float("nan")
            break
    return {"peak_stress_kPa": peak, "strain_at_peak": strain[i], "secant_modulus_MPa": e50,
            "failed": strain[i] < (1 - tail) * strain[-1], "strain_end": strain[-1],
            "strain_step": strain[-1] - strain[-2] if len(strain) > 1 else float("nan")}
