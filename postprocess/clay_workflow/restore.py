"""Takes a study's finished cases back from its published folder (publish.py) into an output
folder that lost them: a full-scale case costs hours, its output folder lives outside git, and
a machine that starts anew has only what was committed. What a case publishes (summary, forces
CSV, plots, wall times, bin.txt) is what the report reads; its restart files and VTK dumps are
not there, so a restored case is not pulled again and its metrics are not recomputed: they stay
those it was published with, and the report says which cases were restored.

A restored case must belong to the bin that OUT holds: the runner rebuilds a lost bin from the
same fragment, seed and ranks, which reproduces it (the bin's build is deterministic), and
before the case counts as finished its published bin (particles, surface) is compared with
the rebuilt one (check_restored)."""
import json
import os
import shutil

from .publish import CASE_FILES, _copy

RECORD = "restored.txt"
BIN_INFO = "restored_bin_info.liggghts"
# the bin's numbers that say it is the same packing; read from soilbin_info.liggghts
BIN_KEYS = ("binParticles", "soilSurface", "binSeed", "binScale")


def bin_numbers(info_path):
    """{name: value} of BIN_KEYS in a soilbin_info.liggghts ('variable NAME equal VALUE')."""
    values = {}
    for line in open(info_path):
        parts = line.split()
        if len(parts) == 4 and parts[0] == "variable" and parts[2] == "equal" and parts[1] in BIN_KEYS:
            values[parts[1]] = float(parts[3])
    return values


def restore_case(source, name, folder, bin_folder, fragment_sha256, settings):
    """Copies the published case SOURCE/cases/NAME into FOLDER (OUT/cases/NAME) and marks it
    finished; False when SOURCE does not hold it finished. The published case must have been
    pulled through a bin of BIN_FOLDER's name, built from the fragment of hash
    FRAGMENT_SHA256, with the runner's SETTINGS ({summary key: value}: scale, travel, density
    scaling): otherwise the published numbers belong to another case, and that is an error."""
    src = os.path.join(source, "cases", name)
    if not os.path.exists(os.path.join(src, "summary.json")):
        return False
    summary = json.load(open(os.path.join(src, "summary.json")))
    pulled_in = os.path.basename(os.path.normpath(open(os.path.join(src, "bin.txt")).read().strip()))
    if pulled_in != os.path.basename(os.path.normpath(bin_folder)):
        raise SystemExit(f"tillage_runner: --restore: {src} was pulled through the bin {pulled_in}, this run's "
                         f"is {os.path.basename(bin_folder)}")
    src_bin = os.path.join(source, "bins", pulled_in)
    stamp = os.path.join(src_bin, "fragment.sha256")
    if not os.path.exists(stamp) or not os.path.exists(os.path.join(src_bin, "soilbin_info.liggghts")):
        raise SystemExit(f"tillage_runner: --restore: {src_bin} has no fragment.sha256 or soilbin_info.liggghts: "
                         "the bin the case was pulled through cannot be checked")
    if open(stamp).read().split()[0] != fragment_sha256:
        raise SystemExit(f"tillage_runner: --restore: the bin of {src} was built from another soil fragment "
                         "than this run's")
    for key, value in settings.items():
        if summary.get(key) is None or abs(summary[key] - value) > 1e-9 * max(1.0, abs(value)):
            raise SystemExit(f"tillage_runner: --restore: {src} ran with {key} = {summary.get(key)}, this run "
                             f"asks for {value:g}")
    os.makedirs(folder, exist_ok=True)
    _copy(src, folder, CASE_FILES)
    shutil.copy2(os.path.join(src_bin, "soilbin_info.liggghts"), os.path.join(folder, BIN_INFO))
    with open(os.path.join(folder, RECORD), "w") as f:
        f.write(os.path.abspath(src) + "\n")
    open(os.path.join(folder, "done"), "w").close()
    return True


def check_restored(folder, bin_folder):
    """The restored case in FOLDER against the bin OUT holds now (BIN_FOLDER, built or rebuilt):
    its summary when the bins agree in BIN_KEYS; an error naming both otherwise."""
    published = bin_numbers(os.path.join(folder, BIN_INFO))
    here = bin_numbers(os.path.join(bin_folder, "soilbin_info.liggghts"))
    off = [k for k in BIN_KEYS if k not in published or k not in here
           or abs(published[k] - here[k]) > 1e-9 * max(1.0, abs(here[k]))]
    if off:
        raise RuntimeError(f"{folder} was restored from {open(os.path.join(folder, RECORD)).read().strip()}, "
                           f"pulled through a bin that is not {bin_folder}: "
                           + ", ".join(f"{k} {published.get(k)} there, {here.get(k)} here" for k in off)
                           + f"; delete {folder} to pull the case again")
    summary = json.load(open(os.path.join(folder, "summary.json")))
    summary["restored_from"] = open(os.path.join(folder, RECORD)).read().strip()
    return summary


def is_restored(folder):
    return os.path.exists(os.path.join(folder, RECORD))
