"""Analytical drafts to set beside the DEM (docs/tillage.md states each model's
assumptions):

- McKyes & Ali (1977) / McKyes (1985) earthmoving equation for a blade of rake
  angle alpha from the horizontal, width w, working depth d:
      P = (gamma d^2 N_gamma + c d N_c + c_a d N_ca + q d N_q) w,  H = P sin(alpha + delta)
  with the planar failure angle beta that minimises P, and the side-crescent
  correction for narrow tines (r = d (cot alpha + cot beta), sin rho = 1, the
  crescents fully developed; Godwin & Spoor 1977 give the same structure).
- ASABE D497 draft, D = F_i (A + B S + C S^2) W T (N; S km/h, W tools, T cm),
  for the implement class nearest each tool, fine-textured soil (F_1 = 1.0),
  evaluated at full size (the 1:3 tool x 3) and scaled to the model by
  (s/3)^2 (forces of a cohesive soil scale with length^2).
"""
import math

from ..io.deck_io import read_fragment


# ASABE D497 implement parameters (A N/cm per tool, B N/(cm km/h), C N/(cm (km/h)^2)),
# fine-textured soil. Values as listed in D497 for these classes; check them
# against your edition before relying on them.
D497 = {
    "cultivator": ("field cultivator, primary tillage", 46.0, 2.8, 0.0),
    "chisel": ("chisel plow, 5 cm straight point", 91.0, 5.4, 0.0),
    "knife": ("subsoiler, narrow point", 226.0, 0.0, 1.8),
    "combined": ("subsoiler, 30 cm winged point", 294.0, 0.0, 2.4),
}


def mckyes(alpha_deg, w, d, gamma_kNm3, c_kPa, phi_deg, delta_deg, ca_kPa, q_kPa=0.0, crescent=True):
    """Minimum draft (kN) over the failure angle beta, and that beta (deg)."""
    a, phi, dl = math.radians(alpha_deg), math.radians(phi_deg), math.radians(delta_deg)
    best = (float("inf"), None)
    for i in range(1, 900):
        b = math.radians(i * 0.1)
        E = math.cos(a + dl) + math.sin(a + dl) / math.tan(b + phi)
        if E <= 0 or b + phi >= math.pi:
            continue
        r = d * (1 / math.tan(a) + 1 / math.tan(b))
        side = (r / w) if crescent else 0.0
        n_gamma = (r / (2 * d)) * (1 + (2.0 / 3.0) * side) / E
        n_c = (1 + 1 / math.tan(b) / math.tan(b + phi)) * (1 + side) / E
        n_ca = (1 - 1 / math.tan(a) / math.tan(b + phi)) / E
        n_q = (r / d) * (1 + side) / E
        P = (gamma_kNm3 * d * d * n_gamma + c_kPa * d * n_c + ca_kPa * d * n_ca + q_kPa * d * n_q) * w
        H = P * math.sin(a + dl)
        if H < best[0]:
            best = (H, i * 0.1)
    return best


def soil_parameters(fragment, depth, scale):
    """Depth-weighted c (kPa), phi (deg), unit weight (kN/m^3), tool friction
    angle and adhesion over the working depth (two layers for hardpan), from a soil
    fragment (its path)."""
    v, props = read_fragment(fragment)
    pan_top = v["clayPanTop"] * scale
    f_pan = 0.0
    if pan_top > 0 and depth > pan_top:
        f_pan = (depth - pan_top) / depth
    mix = lambda up, lo: (1 - f_pan) * up + f_pan * lo  # noqa: E731
    c = mix(v["clayCohesionUpperKPa"], v["clayCohesionLowerKPa"])
    phi = mix(v["clayFrictionAngleUpperDeg"], v["clayFrictionAngleLowerDeg"])
    # bulk unit weight, kN/m^3: the particle density times (1 - the porosity it was made for)
    gamma = mix(v["clayDensityUpper"], v["clayDensityLower"]) * (1 - v["clayPackingPorosity"]) * 9.81 / 1000
    mu_t = mix(props["coefficientFriction"][0][2], props["coefficientFriction"][1][2])
    ca = mix(props["clayCohesion"][0][2], props["clayCohesion"][1][2]) / 1000
    return {"c_kPa": c, "phi_deg": phi, "gamma_kNm3": gamma, "delta_deg": math.degrees(math.atan(mu_t)),
            "ca_kPa": ca, "pan_fraction": f_pan}


def analytical_drafts(tool, t, fragment, scale, speed_ms):
    p = t["parameters"]
    depth = t["working_depth_m"] * scale
    width = t["working_width_m"] * scale
    s = soil_parameters(fragment, depth, scale)
    h3, beta3 = mckyes(p["rake_angle"], width, depth, s["gamma_kNm3"], s["c_kPa"], s["phi_deg"],
                       s["delta_deg"], s["ca_kPa"], crescent=True)
    h2, _ = mckyes(p["rake_angle"], width, depth, s["gamma_kNm3"], s["c_kPa"], s["phi_deg"],
                   s["delta_deg"], s["ca_kPa"], crescent=False)
    label, A, B, C = D497[tool]
    speed_kmh = speed_ms * 3.6
    depth_full_cm = p["depth"] * 3 * 100
    d497_full = 1.0 * (A + B * speed_kmh + C * speed_kmh ** 2) * 1 * depth_full_cm
    return {
        "soil": s, "mckyes_ali_N": h3 * 1000, "mckyes_ali_failure_angle_deg": beta3,
        "mckyes_2d_N": h2 * 1000, "depth_to_width": depth / width,
        "asabe_d497_class": label, "asabe_d497_full_size_N": d497_full,
        "asabe_d497_model_N": d497_full * (scale / 3.0) ** 2,
    }
