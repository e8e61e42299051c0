"""Tier 1 (unit): the progress and ETA of a study (postprocess/clay_workflow/study/status.py,
tillage_runner.py --status) on synthetic case folders: a finished case, one under way (its travel
from its CSV parts, its rate so far), one not started (the mean of the finished), a bin to build
(the mean of the built, or of the build times the restored cases record; a bin whose cases are all
done is not), a case and a bin 2.5 times as long (those means times 2.5), a case not started in a
built bin (the finished cases' wall time per time step times its own steps), and the first segments
of the cases under way against the finished ones' (the machine's speed)."""
import json
import os

from clay_checks import check, finish, work_dir
from clay_workflow.io.interface import BIN_INFO, CSV_COLUMNS
from clay_workflow.study.matrix import bin_dir
from clay_workflow.study.status import case_state, status_lines

work = work_dir("status")


def folder(name, rows=(), wall=(), done=False):
    f = os.path.join(work, "cases", name)
    os.makedirs(f)
    with open(os.path.join(f, "forces_from100.csv"), "w") as fh:
        fh.write(",".join(CSV_COLUMNS["forces"]) + "\n")
        for i, x in enumerate(rows):
            fh.write(f"{100 + i},{x * 30:.4g},{x:.6g},1,0,0\n")
    with open(os.path.join(f, "wall_s.txt"), "w") as fh:
        fh.writelines(f"{w} 2 2.00 2.00 2.00\n" for w in wall)
    if done:
        open(os.path.join(f, "done"), "w").close()
    return f


def bin_folder(name, wall=None):
    b = os.path.join(work, "bins", name)
    os.makedirs(b)
    if wall is not None:
        open(os.path.join(b, "soilbin.restart"), "w").close()
        open(os.path.join(b, "build_wall_s.txt"), "w").write(f"{wall} 2 2.00 2.00 2.00\n")
    return b


done = folder("chisel-hard-dry", [0.0, 0.5], [3600, 3600], done=True)            # 2 h
going = folder("knife-hard-dry", [0.0, 0.05, 0.1], [1800])                        # 100 mm in 0.5 h
fresh = os.path.join(work, "cases", "combined-hard-dry")
b1, b2 = bin_folder("hard-dry-s1", 2400), bin_folder("hardpan-s1")
check(case_state(going, 0.5) == ("under way", 0.1, 1800.0) and case_state(fresh, 0.5)[0] == "not started"
      and case_state(done, 0.5) == ("done", 0.5, 7200.0),
      f"states: {case_state(done, 0.5)}, {case_state(going, 0.5)}, {case_state(fresh, 0.5)}")
lines = status_lines([("chisel-hard-dry", done, b1), ("knife-hard-dry", going, b1),
                      ("combined-hardpan", fresh, b2)], 0.5)
text = "\n".join(lines)
# left: the knife's 400 mm at 0.5 h per 100 mm (2 h), the combined case at the finished mean (2 h),
# the hardpan bin at the built mean (40 min): 4.67 h
check("| knife-hard-dry | under way | 100 of 500 | 0.50 | 2.00 |" in text
      and "| combined-hardpan | not started | 0 of 500 | 0.00 | 2.00 |" in text
      and "1 built, 1 to build (about 40 min each at the paper's length, times a bin's length factor)." in text and "Left: about 4.7 h" in text,
      "the knife's 400 mm left at its rate (2 h), the combined case at the finished mean (2 h), the bin at "
      "the built mean (40 min): about 4.7 h") or print(text)
check("Speed: the cases under way ran their first segment in 1800 s, the finished ones in 3600 s (medians per "
      "unit bin length): 0.50 times." in text,
      "the status compares the first segments of the cases under way and the finished ones (the machine's "
      "speed between sessions)") or print(text)
# a case in a bin 2.5 times as long, not started, and its bin not built: 2.5 times the
# finished mean (5 h) and 2.5 times the built mean (100 min): 4.67 + 5 + 1.67 h
b3 = bin_folder(os.path.basename(bin_dir(work, "hard-dry", 1.0, length=2.5)))
long_case = os.path.join(work, "cases", "long-chisel")
text = "\n".join(status_lines([("chisel-hard-dry", done, b1), ("knife-hard-dry", going, b1),
                               ("combined-hardpan", fresh, b2), ("long-chisel", long_case, b3)], 0.5))
check("| long-chisel | not started | 0 of 500 | 0.00 | 5.00 |" in text and "Left: about 11.3 h" in text,
      "a long bin's case and bin are estimated at the finished and built means times its length factor") or print(text)
# a machine that started anew: the finished chisel restored, its bin (b2) not built again; only
# the bin of the case still to pull (b4) is to build, and only it goes without an estimate
b4 = bin_folder("friable-s1")
text = "\n".join(status_lines([("chisel-hard-dry", done, b2), ("cultivator-friable", fresh, b4)], 0.5))
check("0 built, 1 to build." in text and "; 1 case or bin without an estimate" in text,
      "a bin whose cases are all done is not counted to build (nor estimated)") or print(text)
# the same with the restored chisel's summary recording its bin's build time (50 min): the bin
# to build is estimated at it (the case still to pull at the finished mean, 2 h)
restored = folder("chisel-restored", [0.0, 0.5], [7200], done=True)
json.dump({"bin_wall_s": 3000.0}, open(os.path.join(restored, "summary.json"), "w"))
text = "\n".join(status_lines([("chisel-hard-dry", restored, b2), ("cultivator-friable", fresh, b4)], 0.5))
check("0 built, 1 to build (about 50 min each" in text and "Left: about 2.8 h" in text
      and "without an estimate" not in text,
      "a bin to build is estimated at the build times the restored cases record") or print(text)
check("Left: no estimate yet" in "\n".join(status_lines([("x", fresh, b2)], 0.5)),
      "with nothing finished there is no estimate, and the status says so")
# the time step: a finished soft case (2 h at dt 40 us) and a stiff one (2 h at 10 us), both at
# F = 9; a case not started in a built bin of binDt 5 us pulls at 5 * sqrt(9) = 15 us: the mean
# wall time per step, (2 * 40 + 2 * 10) / 2 = 50 h us, over 15 us is 3.33 h (the mean wall time,
# 2 h, would be wrong by 40 %); in a bin not built yet (its dt unknown) the mean wall time, 2 h
soft = folder("cultivator-soft-wet", [0.0, 0.5], [7200], done=True)
stiff = folder("cultivator-hard-dry", [0.0, 0.5], [7200], done=True)
for f, dt in ((soft, 40e-6), (stiff, 10e-6)):
    json.dump({"dt_s": dt, "mass_scale": 9.0}, open(os.path.join(f, "summary.json"), "w"))
b5 = bin_folder("hardpan-s1-built", 1200)
with open(os.path.join(b5, "soilbin_info.liggghts"), "w") as fh:
    fh.writelines(f"variable {k} equal {5e-6 if k == 'binDt' else 1}\n" for k in BIN_INFO if k != "binSoil")
    fh.write("variable binSoil string soil.liggghts\n")
new_case, other = os.path.join(work, "cases", "combined-hardpan"), os.path.join(work, "cases", "chisel-friable")
text = "\n".join(status_lines([("soft", soft, b1), ("stiff", stiff, b1), ("combined-hardpan", new_case, b5),
                               ("chisel-friable", other, b2)], 0.5))
check("| combined-hardpan | not started | 0 of 500 | 0.00 | 3.33 |" in text
      and "| chisel-friable | not started | 0 of 500 | 0.00 | 2.00 |" in text
      and "at the finished cases' wall time per time step" in text,
      "a case not started in a built bin is estimated at the finished cases' wall time per step times "
      "its own steps (dt = binDt sqrt(F)); one whose bin is not built at their mean wall time") or print(text)
# finished cases of two different F: no F to go by, so the mean wall time again
json.dump({"dt_s": 10e-6, "mass_scale": 1.0}, open(os.path.join(stiff, "summary.json"), "w"))
text = "\n".join(status_lines([("soft", soft, b1), ("stiff", stiff, b1), ("combined-hardpan", new_case, b5)], 0.5))
check("| combined-hardpan | not started | 0 of 500 | 0.00 | 2.00 |" in text,
      "finished cases of different density scalings give no pull dt: the mean wall time") or print(text)
finish()
