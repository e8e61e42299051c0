"""Tier 1 (unit): a study's finished cases taken back from its published folder into an output
folder that lost them (postprocess/clay_workflow/study/restore.py, tillage_runner.py --restore), on
synthetic folders: what is copied and marked, the refusals (another bin, another fragment,
another density scaling, a pull under way in OUT), the check of a rebuilt bin against the
published one, no bin built for restored cases alone, a targeted experiment's variant that
pulls through the baseline's bins, and the report's line naming the restored cases."""
import argparse
import glob
import hashlib
import os
import shutil

import numpy as np

from clay_checks import check, finish, work_dir
from clay_workflow.study import runner
from clay_workflow.study.findings import finished_cases
from clay_workflow.study.matrix import COMPACTION_FACTOR
from clay_workflow.study.report import write_report
from clay_workflow.study.restore import BIN_INFO, RECORD, check_restored, restore_case
from synthetic_cases import write_case

work = work_dir("restore")
fragment = os.path.join(work, "hard-dry.liggghts")
open(fragment, "w").write("# a soil fragment\n")
sha = hashlib.sha256(open(fragment, "rb").read()).hexdigest()


def bin_info(folder, particles=40670, surface=0.287865569240775):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "soilbin_info.liggghts"), "w") as f:
        f.write("# written by input/soilbin/soilbin.liggghts\nvariable binL equal 0.65\n"
                f"variable binScale equal 1.0\nvariable soilSurface equal {surface!r}\n"
                f"variable binParticles equal {particles}\nvariable binSeed equal 0\n")


# the published study: a finished chisel pulled through bins/hard-dry-s1, its bin's info and stamp
pub = os.path.join(work, "published")
pub_case, pub_bin = os.path.join(pub, "cases", "chisel-hard-dry"), os.path.join(pub, "bins", "hard-dry-s1")
write_case(pub, "chisel-hard-dry", 36800.0, 0.2, np.random.default_rng(1))
os.remove(os.path.join(pub_case, "done"))  # publish.py copies no marker
open(os.path.join(pub_case, "bin.txt"), "w").write("/some/machine/out/bins/hard-dry-s1\n")
summary = os.path.join(pub_case, "summary.json")
text = open(summary).read().replace('"mass_scale": 9.0', '"mass_scale": 9.0, "scale": 1.0, "travel_m": 0.5')
open(summary, "w").write(text)
bin_info(pub_bin)
open(os.path.join(pub_bin, "fragment.sha256"), "w").write(f"{sha}  {fragment}\n")

out = os.path.join(work, "out")
settings = {"scale": 1.0, "travel_m": 0.5, "mass_scale": 9.0}
folder = os.path.join(out, "cases", "chisel-hard-dry")
rebuilt = os.path.join(out, "bins", "hard-dry-s1")
check(restore_case(pub_case, pub_bin, folder, rebuilt, sha, settings),
      "a case finished in the published folder is restored")
check(all(os.path.exists(os.path.join(folder, f)) for f in ("summary.json", "forces.csv", "bin.txt", "done",
                                                            RECORD, BIN_INFO)),
      "its summary, forces, bin record and the published bin's info are copied, and it is marked finished")
knife = os.path.join(out, "cases", "knife-hard-dry")
check(not restore_case(os.path.join(pub, "cases", "knife-hard-dry"), pub_bin, knife, rebuilt, sha, settings)
      and not os.path.exists(knife),
      "a case the published folder does not hold is not restored and leaves nothing behind")


def refused(why, *call_args):
    try:
        restore_case(*call_args)
    except SystemExit as e:
        return why in str(e)
    return False


fresh = os.path.join(work, "other-out", "cases", "chisel-hard-dry")
check(refused("was pulled through the bin hard-dry-s1", pub_case, pub_bin, fresh,
              os.path.join(out, "bins", "hard-dry-s1-seed1"), sha, settings),
      "a case pulled through another bin than the run's is refused")
check(refused("another soil fragment", pub_case, pub_bin, fresh, rebuilt, "0" * 64, settings),
      "a case whose bin was built from another soil fragment is refused")
check(refused("mass_scale = 9.0, this run asks for 4", pub_case, pub_bin, fresh, rebuilt, sha,
              dict(settings, mass_scale=4.0)),
      "a case pulled with another density scaling is refused, naming it")
check(not os.path.exists(fresh), "a refused case leaves nothing in OUT")

# the bin in OUT: not built (nothing is pulled through it), built as the published one, or not
check(check_restored(folder)["draft_mean_N"] == 36800.0,
      "a restored case whose bin is not built in OUT counts as finished")
bin_info(rebuilt, particles=40671)
check(check_restored(folder)["draft_mean_N"] == 36800.0,
      "a bin folder without its restart (a build cut short) is not a bin to compare with")
open(os.path.join(rebuilt, "soilbin.restart"), "w").close()
try:
    runner.check_restored_in([out])
    check(False, "a rebuilt bin of another packing is an error")
except RuntimeError as e:
    check("binParticles 40670.0 there, 40671.0 here" in str(e) and "delete" in str(e),
          "a rebuilt bin of another packing is an error that names the difference and the way out")
bin_info(rebuilt)
check(check_restored(folder)["draft_mean_N"] == 36800.0,
      "a restored case counts as finished when the rebuilt bin is the published one")

# through the runner: a case under way in OUT is neither overwritten nor restored over
args = argparse.Namespace(out=out, scale=1.0, compaction=COMPACTION_FACTOR, bin_length=1.0, seed=0,
                          soils=work, travel=0.5, mass_scale=9.0)
os.makedirs(knife)
open(os.path.join(knife, "forces_from0.csv"), "w").close()
check(runner.restore_tasks([(args, ("knife", "hard-dry", 0))], pub, out) == [],
      "a pull under way in OUT that FROM does not hold is left to go on")
shutil.copytree(pub_case, os.path.join(pub, "cases", "knife-hard-dry"))
try:
    runner.restore_tasks([(args, ("knife", "hard-dry", 0))], pub, out)
    check(False, "a pull under way in OUT is not restored over")
except SystemExit as e:
    check("a pull under way" in str(e), "a pull under way in OUT is not restored over")
shutil.rmtree(knife)
shutil.rmtree(os.path.join(pub, "cases", "knife-hard-dry"))
check(runner.restore_tasks([(args, ("chisel", "hard-dry", 0)), (args, ("knife", "hard-dry", 0))], pub, out) == [],
      "a case already finished in OUT is left as it is, one not published is left to pull")
name, restored = runner.run_case(args, "chisel", "hard-dry", 0)
check(name == "chisel-hard-dry" and restored["draft_mean_N"] == 36800.0
      and not os.path.exists(os.path.join(folder, "screen.txt")),
      "the runner takes a restored case as finished and pulls nothing")

# a targeted experiment's variant (OUT/experiments/V) pulling through the baseline's bins, restored
# from the same layout under FROM; with every case restored, the runner builds no bin at all
vpub = os.path.join(pub, "experiments", "brittle")
shutil.copytree(os.path.join(pub, "cases"), os.path.join(vpub, "cases"))
shutil.copytree(pub_bin, os.path.join(pub, "experiments", "baseline", "bins", "hard-dry-s1"))
for f in glob.glob(os.path.join(vpub, "cases", "*", "bin.txt")):
    open(f, "w").write("/old/out/experiments/baseline/bins/hard-dry-s1\n")
vargs = argparse.Namespace(**dict(vars(args), out=os.path.join(out, "experiments", "brittle"),
                                  bins_out=os.path.join(out, "experiments", "baseline")))
check(runner.restore_tasks([(vargs, ("chisel", "hard-dry", 0))], pub, out)
      == [os.path.join("experiments", "brittle", "cases", "chisel-hard-dry")],
      "a variant's case is restored from FROM's copy of its OUT, its bin from FROM's copy of the baseline's")
check(runner.run_tasks([(vargs, ("chisel", "hard-dry", 0))], 1) == 0
      and not os.path.exists(os.path.join(out, "experiments", "baseline", "bins")),
      "with every case restored the runner builds no bin and pulls nothing")

# the report says which cases were restored, by a path inside the checkout or as given
res = finished_cases(out)
check(res["chisel-hard-dry"].get("restored_from") == pub_case,
      "the report's cases know which were restored and from where")
# published, a bin's info and stamp name the fragment by its path in the repository, not the machine's
from clay_workflow.io.paths import ROOT
from clay_workflow.study.publish import publish_bin
built = os.path.join(work, "built-bin")
os.makedirs(built)
fragment = os.path.join(ROOT, "input", "soils", "calibrated", "hard-dry.liggghts")
for name, text in (("build_wall_s.txt", "3339.9 2 2.0 2.0 2.0\n"), ("packing.txt", "bin porosity 0.36\n"),
                   ("soilbin_info.liggghts", f"variable binSoil string {fragment}\n"),
                   ("fragment.sha256", f"{'0' * 64}  {fragment}\n")):
    open(os.path.join(built, name), "w").write(text)
shown = os.path.join(work, "shown-bin")
publish_bin(built, shown)
texts = [open(os.path.join(shown, n)).read() for n in ("soilbin_info.liggghts", "fragment.sha256")]
check(all(ROOT not in t and "input/soils/calibrated/hard-dry.liggghts" in t for t in texts),
      f"a published bin names its fragment by the repository's path: {texts}")
report = open(write_report(out, res, 1.0)).read()
check("Restored from a published folder" in report and "chisel-hard-dry (`" in report,
      "the report names the restored cases") or print(report)
finish()
