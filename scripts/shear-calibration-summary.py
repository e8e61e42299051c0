#!/usr/bin/python3
"""The summary of a soil state calibrated in shear (docs/calibration.md, calibrating in shear):
the joint calibration's best candidate over its packings, the shear box on its calibrated
fragment (not fitted on), the bin check, and every check of the calibration's targets with its
number; copies the plots beside it.

  scripts/shear-calibration-summary.py STATE RUN_DIR BOX_DIR BIN_CHECK_DIR OUT FRAGMENTS

RUN_DIR: postprocess/calibrate_joint.py's --run-dir; BOX_DIR: postprocess/shear_box.py's --out
on RUN_DIR/calibrated.liggghts; BIN_CHECK_DIR: scripts/bin-check.sh's OUT (or '-': not run).
Writes OUT/summary.json ({STATE: {...}}, merged into an existing one), OUT/STATE/*.png and
FRAGMENTS/STATE.liggghts (the calibrated fragment headed by its checks)."""
import json
import os
import re
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "postprocess"))
# the bin check's band and plate rule are the study report's (one source)
from clay_workflow.study.findings import PLATE  # noqa: E402
from clay_workflow.study.magnitudes import BAND  # noqa: E402

def main(state, run_dir, box_dir, bin_dir, out, fragments):
    for what, path in (("RUN_DIR", os.path.join(run_dir, "best.json")),
                       ("BOX_DIR", os.path.join(box_dir, "summary.json"))):
        if not os.path.exists(path):
            sys.exit(f"shear-calibration-summary: {what} = {os.path.dirname(path)}: no {os.path.basename(path)}")
    best = json.load(open(os.path.join(run_dir, "best.json"), encoding="utf-8"))
    box = json.load(open(os.path.join(box_dir, "summary.json"), encoding="utf-8"))
    t, r = best["targets"], best["repeats"]
    fit = box.get("peak_fit") or {}
    s = {"ucs_peak_kPa": r["ucs_peak_kPa"]["mean"], "ucs_peak_sd_kPa": r["ucs_peak_kPa"]["sd"],
         "q_u_target_kPa": t["q_u_kPa"], "e50_MPa": r["e50_MPa"]["mean"], "E_target_MPa": t["E_MPa"],
         "triaxial_c_kPa": r["c_kPa"]["mean"], "triaxial_c_sd_kPa": r["c_kPa"]["sd"],
         "triaxial_c_se_kPa": best["numbers"]["c_se_kPa"],
         "triaxial_phi_deg": r["phi_deg"]["mean"], "triaxial_phi_sd_deg": r["phi_deg"]["sd"],
         "triaxial_phi_se_deg": best["numbers"]["phi_se_deg"],
         "mohr_coulomb_over_ucs": r["mohr_coulomb_over_ucs"]["mean"],
         "packings": len(r["c_kPa"]["values"]), "per_packing": r,
         "shear_c_kPa": fit.get("c_kPa"), "shear_c_se_kPa": fit.get("c_se_kPa"),
         "shear_phi_deg": fit.get("phi_deg"), "shear_phi_se_deg": fit.get("phi_se_deg"),
         "shear_failed_at_kPa": {f"{x['sigma_target_kPa']:g}": bool(x["failed"]) for x in box["runs"]},
         "shear_peak_kPa": {f"{x['sigma_target_kPa']:g}": x["peak_kPa"] for x in box["runs"]},
         "c_target_kPa": t["c_kPa"], "phi_target_deg": t["phi_deg"],
         "options": best["options"] and os.path.relpath(best["options"], ROOT),
         "parameters": best["params"], "evaluations": best["evaluations"], "candidates": best["history"]}
    if bin_dir != "-":
        bc = json.load(open(os.path.join(bin_dir, "bin-check.json"), encoding="utf-8"))
        for c in bc["cases"]:  # McKyes-Ali also at the model's own c and phi (the triaxial's)
            c["mckyes_ali_model_N"] = mckyes_ali_model(os.path.join(bin_dir, "soils", "hard-dry.liggghts"),
                                                       s["triaxial_c_kPa"], s["triaxial_phi_deg"])
            c["draft_over_mckyes_ali_model"] = c["draft_mean_N"] / c["mckyes_ali_model_N"]
        s["bin_check"] = bc
        s["specimen_dry_density_g_cm3"] = bc["specimen_dry_density_g_cm3"]
        s["bin_dry_density_g_cm3"] = [c["bin_dry_density_g_cm3"] for c in bc["cases"]]
    checks = {
        "peak_within_10pct": abs(s["ucs_peak_kPa"] / t["q_u_kPa"] - 1) <= 0.10,
        "triaxial_c_within_20pct": abs(s["triaxial_c_kPa"] / t["c_kPa"] - 1) <= 0.20,
        "triaxial_phi_within_4deg": abs(s["triaxial_phi_deg"] - t["phi_deg"]) <= 4,
        "mohr_coulomb_within_20pct": abs(s["mohr_coulomb_over_ucs"] - 1) <= 0.20,
        "shear_box_c_within_25pct": fit.get("c_kPa") is not None and abs(fit["c_kPa"] / t["c_kPa"] - 1) <= 0.25,
        "shear_box_phi_within_5deg": fit.get("phi_deg") is not None and abs(fit["phi_deg"] - t["phi_deg"]) <= 5,
        "e50_within_factor_2": s["e50_MPa"] >= t["E_MPa"] / 2}
    if bin_dir != "-":
        cases = s["bin_check"]["cases"]
        checks["bin_draft_within_0.5_1.5_mckyes_ali"] = all(BAND[0] <= c["draft_over_mckyes_ali"] <= BAND[1]
                                                            for c in cases)
        checks["bin_far_field_under_20pct"] = all(c["far_over_path"] <= PLATE for c in cases)
        checks["bin_density_within_2pct"] = all(c["bin_over_specimen_density"] is not None
                                                and abs(c["bin_over_specimen_density"] - 1) <= 0.02 for c in cases)
    s["checks"] = checks
    os.makedirs(os.path.join(out, state), exist_ok=True)
    path = os.path.join(out, "summary.json")
    allstates = json.load(open(path, encoding="utf-8")) if os.path.exists(path) else {}
    allstates[state] = s
    with open(path, "w", encoding="utf-8") as f:
        json.dump(allstates, f, indent=1)
    for src, name in ((os.path.join(run_dir, "search.png"), "search.png"),
                      (os.path.join(run_dir, best["folder"], "triaxial.png"), "triaxial.png"),
                      (os.path.join(box_dir, "shear.png"), "shear-box.png")):
        if os.path.exists(src):
            shutil.copy(src, os.path.join(out, state, name))
    for k, v in checks.items():
        print(f"{state}: {k}: {'met' if v else 'NOT met'}")
    os.makedirs(fragments, exist_ok=True)
    write_fragment(state, run_dir, s, os.path.join(fragments, f"{state}.liggghts"))


def write_fragment(state, run_dir, s, dest):
    """The calibrated fragment (RUN_DIR/calibrated.liggghts) headed by how it was made and every
    check with its number: the file to copy to a --soils folder."""
    cmd = open(os.path.join(run_dir, "best.liggghts"), encoding="utf-8").readlines()[1].lstrip("# ").strip()
    cmd = cmd.replace(os.path.abspath(run_dir), "OUT").replace(ROOT + "/", "")
    # the executable is the machine's, not the soil's: a reader runs their own build
    cmd = re.sub(r" --exe \S+", "", cmd)
    bc = s.get("bin_check", {}).get("cases", [])
    lines = [f"# soil state {state} calibrated in shear (postprocess/calibrate_joint.py; docs/calibration.md)",
             f"# command: {cmd}",
             f"# options: {s['options']}; fitted: {json.dumps(s['parameters'])}",
             f"# unconfined peak {s['ucs_peak_kPa']:.0f} ± {s['ucs_peak_sd_kPa']:.0f} kPa against q_u "
             f"{s['q_u_target_kPa']:.0f} kPa; E50 {s['e50_MPa']:.1f} MPa against E {s['E_target_MPa']:.1f} MPa "
             f"({s['packings']} packings)",
             f"# triaxial c {s['triaxial_c_kPa']:.0f} ± {s['triaxial_c_sd_kPa']:.0f} kPa (state {s['c_target_kPa']:g}), "
             f"phi {s['triaxial_phi_deg']:.1f} ± {s['triaxial_phi_sd_deg']:.1f} deg (state {s['phi_target_deg']:g}); "
             f"2c tan(45 + phi/2) / peak {s['mohr_coulomb_over_ucs']:.2f}",
             f"# shear box (not fitted on) c {s['shear_c_kPa']:.0f} kPa, phi {s['shear_phi_deg']:.1f} deg"]
    for c in bc:
        lines.append(f"# bin check seed {c['seed']} (half scale, chisel): draft {c['draft_mean_N']:.0f} N = "
                     f"{c['draft_over_mckyes_ali']:.2f} McKyes-Ali ({c['draft_over_mckyes_ali_model']:.2f} at the "
                     f"model's c, phi); far field {100 * c['far_over_path']:.0f} % of the path's; bin dry density "
                     f"{c['bin_dry_density_g_cm3']:.3f} g/cm^3 ({100 * (c['bin_over_specimen_density'] - 1):+.1f} % "
                     "against the specimen)")
    failed = [k for k, v in s["checks"].items() if not v]
    lines.append("# checks failed: " + (", ".join(failed) if failed else "none"))
    with open(dest, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n" + open(os.path.join(run_dir, "calibrated.liggghts"), encoding="utf-8").read())


def mckyes_ali_model(fragment, c_kpa, phi_deg, tool="chisel", scale=0.5):
    """McKyes-Ali's draft (N) of the tool at the bin check's scale with the soil's c and phi
    replaced by the model's own (its unit weight, tool friction and adhesion the fragment's)."""
    from clay_workflow.tillage.analytical import mckyes, soil_parameters
    t = json.load(open(os.path.join(ROOT, "meshes", "tools.json"), encoding="utf-8"))[tool]
    depth, width = t["working_depth_m"] * scale, t["working_width_m"] * scale
    soil = soil_parameters(fragment, depth, scale)
    h, _ = mckyes(t["parameters"]["rake_angle"], width, depth, soil["gamma_kNm3"], c_kpa, phi_deg,
                  soil["delta_deg"], soil["ca_kPa"], crescent=True)
    return h * 1000


if __name__ == "__main__":
    if len(sys.argv) != 7:
        sys.exit(__doc__.split("\n\n")[1].strip())
    main(*sys.argv[1:])
