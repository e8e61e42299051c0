#!/usr/bin/python3
"""Unit tier: the pure parts of postprocess/calibrate_states.py (no LIGGGHTS):
the targets read from a soil fragment, the
hardpan-upper fragment agreeing with the hardpan profile's upper layer, the
calibrated fragment's header and fitted lines, the stand-in of a state that
could not be calibrated, and the refusal of an unknown state and of a bad
--k3-start."""
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from clay_workflow.lab.calibration_states import (calibrated_fragment, prepared_fragment, profile_fragment,
                                              publish_standins, state_targets, ucs_strength_measured)
from clay_workflow.io.interface import CALIBRATED_VARIABLES
from clay_workflow.io.deck_io import calibration_status, fix_prefix, property_line, read_fragment
from clay_checks import check, finish, work_dir


soils = os.path.join(ROOT, "input", "soils")
t = state_targets(os.path.join(soils, "hard-dry.liggghts"))
v, props = read_fragment(os.path.join(soils, "hard-dry.liggghts"))
check(t["c_target_kPa"] == v["clayCohesionUpperKPa"] and t["E_target_MPa"] == v["clayYoungsUpper"] / 1e6
      and t["k3_start"] == props["clayCohesionK3"][0][0]
      # clay-soil's q_u (the fragment's) is 2 c tan(45 deg + phi/2) of the fragment's own c and phi
      and abs(t["q_u_target_kPa"] / (2 * v["clayCohesionUpperKPa"]
                                     * math.tan(math.radians(45 + v["clayFrictionAngleUpperDeg"] / 2))) - 1) < 1e-9,
      f"hard-dry targets from its fragment: c {t['c_target_kPa']} kPa, E {t['E_target_MPa']} MPa, "
      f"q_u {t['q_u_target_kPa']:.1f} kPa")
up = state_targets(os.path.join(soils, "hardpan-upper.liggghts"))
hv, hp = read_fragment(os.path.join(soils, "hardpan.liggghts"))
check(up["c_target_kPa"] == hv["clayCohesionUpperKPa"] and up["phi_target_deg"] == hv["clayFrictionAngleUpperDeg"]
      and up["k3_start"] == hp["clayCohesionK3"][0][0],
      "hardpan-upper.liggghts is the hardpan profile's upper layer (c, phi, k3)")
low = (hv["clayCohesionLowerKPa"], hv["clayFrictionAngleLowerDeg"], hp["clayCohesionK3"][1][1])
check(low == (v["clayCohesionUpperKPa"], v["clayFrictionAngleUpperDeg"], props["clayCohesionK3"][0][0]),
      "the hardpan's lower layer is the hard-dry state (so its calibration is hard-dry's)")
work = work_dir("cs")
best = os.path.join(work, "best.liggghts")
prefix = fix_prefix(os.path.join(soils, "hard-dry.liggghts"))
open(best, "w").write("# best fit\n" + property_line("clayCohesionK3", [[1, 1, 2], [1, 1, 2], [2, 2, 2]],
                                                    prefix))
summary = {"ucs_peak_kPa": 360.0, "q_u_target_kPa": 366.8, "e50_MPa": 12.0, "E_target_MPa": 119.8,
           "shear_c_kPa": 150.0, "c_target_kPa": 163, "shear_phi_deg": 7.0, "phi_target_deg": 6.744,
           "parameters": {"clayCohesionK3": 1.0}, "compaction_stress_kPa": 1955.0, "specimen_pressed_density": 1.4}
prepared = prepared_fragment(os.path.join(soils, "hard-dry.liggghts"), os.path.join(work, "prepared.liggghts"),
                             1955123.456)
pv, _ = read_fragment(prepared)
check(all(pv[name] == 1955123.456 for name in CALIBRATED_VARIABLES) and pv["clayUcsUpperKPa"] == v["clayUcsUpperKPa"],
      "the prepared fragment is the state's with its measured compaction stress for both layers "
      f"({', '.join(CALIBRATED_VARIABLES)})")
again = prepared_fragment(prepared, os.path.join(work, "again.liggghts"), 1.0e6)
check(open(again).read() == open(prepared).read(),
      "a fragment that carries its compaction stress keeps it (its specimen was pressed to it)")
text = calibrated_fragment("hard-dry", prepared, best, "calibrate.py --x", summary)
lines = text.splitlines()
check(lines[0].startswith("# calibrated soil state hard-dry") and "# command: calibrate.py --x" in lines
      and text.split("# fitted values\n")[-1].startswith(f"unfix {prefix}clayCohesionK3\nfix cal_clayCohesionK3")
      and "# best fit" not in text and "# pressed to 1955.0 kPa" in text
      and "variable clayCompactionStressUpper equal 1955123.456" in text,
      "the calibrated fragment: header with the command and numbers, the soil fragment, the fitted lines")
# the calibrated hardpan profile: each layer's fitted k3 and compaction stress
layer_files = {}
for layer, k3, stress in (("upper", 0.0021, 1.0e6), ("lower", 0.0011, 2.0e6)):
    fitted = os.path.join(work, f"best-{layer}.liggghts")
    open(fitted, "w").write(property_line("clayCohesionK3", [[k3, k3, 9], [k3, k3, 9], [9, 9, 9]], prefix))
    state = "hardpan-upper" if layer == "upper" else "hard-dry"
    prep = prepared_fragment(os.path.join(soils, f"{state}.liggghts"), os.path.join(work, f"prep-{layer}.liggghts"),
                             stress)
    layer_files[layer] = os.path.join(work, f"cal-{layer}.liggghts")
    open(layer_files[layer], "w").write(calibrated_fragment(state, prep, fitted, "calibrate.py --x", summary))
profile = os.path.join(work, "hardpan.liggghts")
open(profile, "w").write(profile_fragment(os.path.join(soils, "hardpan.liggghts"), layer_files["upper"],
                                          layer_files["lower"]))
fv, fp = read_fragment(profile)
k = fp["clayCohesionK3"]
check(k[0][0] == k[0][1] == k[1][0] == 0.0021 and k[1][1] == 0.0011 and k[0][2] == hp["clayCohesionK3"][0][2]
      and fv["clayCompactionStressUpper"] == 1.0e6 and fv["clayCompactionStressLower"] == 2.0e6
      and fv["clayPanTop"] == hv["clayPanTop"],
      "the calibrated profile: each layer's fitted k3 (across the boundary the upper's, the tool pairs the "
      "profile's) and each layer's compaction stress")
# a state the summary says is not calibrated gets a stand-in: its uncalibrated fragment under
# a header with the reason, no compaction stress; a calibrated fragment is never overwritten
standins = os.path.join(work, "calibrated")
os.makedirs(standins)
written = publish_standins({"soft-wet": {"calibrated": False, "error": "collapses when demoulded"},
                            "hard-dry": {"calibrated": True}}, soils, standins)
sw = os.path.join(standins, "soft-wet.liggghts")
swv, _ = read_fragment(sw)
check(written == ["soft-wet"] and sorted(os.listdir(standins)) == ["soft-wet.liggghts"]
      and open(sw).read().endswith(open(os.path.join(soils, "soft-wet.liggghts")).read())
      and "# why: collapses when demoulded" in open(sw).read()
      and not any(n in swv for n in CALIBRATED_VARIABLES) and calibration_status(sw) == "stand-in",
      "the stand-in of a state that could not be calibrated: its fragment unchanged, headed by the reason")
check(calibration_status(profile) == "calibrated"
      and calibration_status(os.path.join(soils, "hard-dry.liggghts")) == "uncalibrated",
      "calibration_status tells a calibrated fragment from clay-soil's")
open(os.path.join(standins, "friable.liggghts"), "w").write(open(profile).read())
try:
    publish_standins({"friable": {"calibrated": False, "error": "x"}}, soils, standins)
    refused = False
except SystemExit as e:
    refused = "is a calibrated fragment" in str(e)
check(refused, "a calibrated fragment is not overwritten by a stand-in")
# ASTM D2166's strength: a failed specimen, or one tested to 15 % (its last record may fall
# one record interval short of it); a shorter test of a specimen that did not fail gives none
check(ucs_strength_measured({"failed": False, "strain_end": 0.14994, "strain_step": 0.0005})
      and ucs_strength_measured({"failed": True, "strain_end": 0.04, "strain_step": 0.0005})
      and not ucs_strength_measured({"failed": False, "strain_end": 0.1490, "strain_step": 0.0005})
      and not ucs_strength_measured({"failed": False, "strain_end": 0.08, "strain_step": 0.0005}),
      "the UCS strength is measured by a failed specimen or a test to 15 % within its last record")
p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "calibrate_states.py"), "--out", work,
                    "--states", "loam"], capture_output=True, text=True)
check(p.returncode != 0 and "unknown state loam" in p.stderr, "an unknown state is refused before anything runs")
for bad, says in (("hard-dry=-0.001", "clayCohesionK3 of hard-dry must be a finite number > 0"),
                  ("hard-dry=abc", "clayCohesionK3 of hard-dry must be a finite number > 0"),
                  ("hard-dry=inf", "clayCohesionK3 of hard-dry must be a finite number > 0"),
                  ("loam=0.001", "unknown state loam")):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "calibrate_states.py"), "--out", work,
                        "--states", "hard-dry", "--k3-start", bad], capture_output=True, text=True)
    check(p.returncode == 2 and says in p.stderr and len(p.stderr.splitlines()) == 1 and not os.path.exists(os.path.join(work, "hard-dry")),
          f"--k3-start {bad} is refused before anything runs ({says})")
finish()
