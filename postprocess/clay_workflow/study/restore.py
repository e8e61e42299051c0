"""Takes a study's finished cases back from its published folder (publish.py) into an output
folder that lost them: a full-scale case costs hours, its output folder lives outside git, and
a machine that starts anew has only what was committed. What a case publishes (summary, forces
CSV, plots, wall times, bin.txt) is what the report reads; its restart files and VTK dumps are
not there, so a restored case is not pulled again and its metrics are not recomputed: they stay
those it was published with, and the report says which cases were restored.

A restored case must belong to the bin that OUT holds: the runner rebuilds a lost bin from the
same fragment, seed and ranks, which reproduces it (the bin's build is deterministic), and
once the bin is built in OUT (for a case still to pull through it) the published bin
(particles, surface, seed, scale) is compared with it (check_restored). A bin that no case
in OUT is left to pull through is not built again."""
import glob
import json
import os
import shutil

from .publish import CASE_FILES, copy_matching

RECORD = "restored.txt"
BIN_INFO = "restored_bin_info.liggghts"
# the bin's numbers that say it is the same packing; read from soilbin_info.liggghts
BIN_KEYS = ("binParticles", "soilSurface", "binSeed", "binScale")


def bin_numbers(info_path):
    """{name: value} of BIN_KEYS in a soilbin_info.liggghts ('variable NAME equal VALUE')."""
    values = {}
    for line in open(info_path, encoding="utf-8"):
        parts = line.split()
        if len(parts) == 4 and parts[0] == "variable" and parts[2] == "equal" and parts[1] in BIN_KEYS:
            values[parts[1]] = float(parts[3])
    return values


def restore_case(src, src_bin, folder, bin_folder, fragment_sha256, settings):
    """Copies the published case SRC into FOLDER (OUT/cases/<case>) and marks it finished;
    False when SRC does not hold a finished case. SRC must have been pulled through the bin
    SRC_BIN (the published copy of BIN_FOLDER, the run's bin of that case: the same name),
    built from the fragment of hash FRAGMENT_SHA256, with the runner's SETTINGS ({summary
    key: value}: scale, travel, density scaling): otherwise the published numbers belong to
    another case, and that is an error."""
    if not os.path.exists(os.path.join(src, "summary.json")):
        return False
    summary = json.load(open(os.path.join(src, "summary.json"), encoding="utf-8"))
    pulled_in = os.path.basename(os.path.normpath(open(os.path.join(src, "bin.txt"), encoding="utf-8").read().strip()))
    if pulled_in != os.path.basename(os.path.normpath(bin_folder)):
        raise SystemExit(f"tillage_runner: --restore: {src} was pulled through the bin {pulled_in}, this run's "
                         f"is {os.path.basename(bin_folder)}")
    stamp = os.path.join(src_bin, "fragment.sha256")
    if not os.path.exists(stamp) or not os.path.exists(os.path.join(src_bin, "soilbin_info.liggghts")):
        raise SystemExit(f"tillage_runner: --restore: {src_bin} has no fragment.sha256 or soilbin_info.liggghts: "
                         f"the bin {src} was pulled through cannot be checked")
    if open(stamp, encoding="utf-8").read().split()[0] != fragment_sha256:
        raise SystemExit(f"tillage_runner: --restore: the bin of {src} was built from another soil fragment "
                         "than this run's")
    for key, value in settings.items():
        if summary.get(key) is None or abs(summary[key] - value) > 1e-9 * max(1.0, abs(value)):
            raise SystemExit(f"tillage_runner: --restore: {src} ran with {key} = {summary.get(key)}, this run "
                             f"asks for {value:g}")
    os.makedirs(folder, exist_ok=True)
    copy_matching(src, folder, CASE_FILES)
    shutil.copy2(os.path.join(src_bin, "soilbin_info.liggghts"), os.path.join(folder, BIN_INFO))
    with open(os.path.join(folder, RECORD), "w", encoding="utf-8") as f:
        f.write(f"{os.path.abspath(src)}\n{os.path.abspath(bin_folder)}\n")
    open(os.path.join(folder, "done"), "w", encoding="utf-8").close()
    return True


def source_of(folder):
    """The published case a restored case folder was copied from."""
    return open(os.path.join(folder, RECORD), encoding="utf-8").read().splitlines()[0]


def check_restored(folder):
    """The restored case in FOLDER against its bin in OUT (restored.txt's second line): its
    summary when the bin is not built here (nothing is pulled through it in OUT) or agrees
    with the published one in BIN_KEYS; an error naming both otherwise."""
    record = open(os.path.join(folder, RECORD), encoding="utf-8").read().splitlines()
    if len(record) != 2:
        raise RuntimeError(f"{folder}/{RECORD} does not name the published case and the bin in OUT: "
                           f"delete {folder} and restore it again")
    bin_folder = record[1]
    summary = json.load(open(os.path.join(folder, "summary.json"), encoding="utf-8"))
    info = os.path.join(bin_folder, "soilbin_info.liggghts")
    if not os.path.exists(os.path.join(bin_folder, "soilbin.restart")):
        return summary
    published, here = bin_numbers(os.path.join(folder, BIN_INFO)), bin_numbers(info)
    off = [k for k in BIN_KEYS if k not in published or k not in here
           or abs(published[k] - here[k]) > 1e-9 * max(1.0, abs(here[k]))]
    if off:
        raise RuntimeError(f"{folder} was restored from {source_of(folder)}, pulled through a bin that is not "
                           f"{bin_folder}: " + ", ".join(f"{k} {published.get(k)} there, {here.get(k)} here" for k in off)
                           + f"; delete {folder} to pull the case again")
    return summary


def check_restored_in(outs):
    """check_restored for every restored case in the OUTs (after their bins were built: a bin
    built for a new case must be the one the restored cases in it were pulled through)."""
    for out in outs:
        for record in sorted(glob.glob(os.path.join(out, "cases", "*", RECORD))):
            check_restored(os.path.dirname(record))


def is_restored(folder):
    return os.path.exists(os.path.join(folder, RECORD))
