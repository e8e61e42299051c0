"""Unit tier: the decks and postprocess/ agree on the names they share. postprocess/'s side is
clay_workflow/io/interface.py; this reads the decks and the committed soil fragments and fails
when a CSV column, an info-file variable, a fragment variable or the fix-ID prefix differs.

usage: PYTHONPATH=postprocess:tests/support python3 tests/python/test_interfaces.py
"""
import glob
import os
import re

from clay_checks import check, finish
from clay_workflow.io import interface
from clay_workflow.io.deck_io import read_fragment
from clay_workflow.io.paths import ROOT


def text(path):
    return open(os.path.join(ROOT, path)).read().replace("&\n", " ")


# 1. every CSV a deck writes has the columns the Python readers expect
for kind, columns in interface.CSV_COLUMNS.items():
    writer = interface.CSV_WRITERS[kind]
    titles = re.findall(r'title\s+"([^"]*)"', text(writer))
    check(",".join(columns) in titles,
          f"{writer} writes the {kind} columns {','.join(columns)} (titles there: {titles})")

# 2. the info files: every variable the Python reads is one the deck prints
for names, writer, quote in ((interface.BIN_INFO, interface.BIN_INFO_WRITER, '"'),
                             (interface.PULL_START, interface.PULL_START_WRITER, "'")):
    written = set(re.findall(rf"print\s+{quote}variable\s+(\w+)\s+(?:equal|string)", text(writer)))
    missing = [n for n in names if n not in written]
    check(not missing, f"{writer} writes every variable postprocess/ reads from it (missing: {missing})")

# 3. the soil fragments: the variables the Python reads, and the fix-ID prefix they state
fragments = sorted(glob.glob(os.path.join(ROOT, "input", "soils", "*.liggghts")))
check(len(fragments) >= 5, f"{len(fragments)} committed soil fragments")
for path in fragments:
    name = os.path.relpath(path, ROOT)
    variables, _ = read_fragment(path)
    missing = [v for v in interface.FRAGMENT_VARIABLES if v not in variables]
    check(not missing, f"{name} has every variable postprocess/ reads (missing: {missing})")
    prefix = variables.get(interface.FIX_PREFIX_VARIABLE)
    fixes = re.findall(r"^fix\s+(\S+)\s+all\s+property/global\s+(\S+)", open(path).read(), flags=re.M)
    wrong = [f for f, prop in fixes if f != f"{prefix}{prop}"]
    check(prefix is not None and fixes and not wrong,
          f"{name}: its {len(fixes)} property fixes are named {prefix}<property> (not so: {wrong})")

# 3b. a calibrated fragment carries its state's compaction stress; a stand-in (a state that
# could not be calibrated) carries none and says why; the runner's matrix has every state
calibrated = sorted(glob.glob(os.path.join(ROOT, "input", "soils", "calibrated", "*.liggghts")))
for path in calibrated:
    variables, _ = read_fragment(path)
    head = open(path).read().splitlines()[:2]
    if head[0].startswith(interface.STANDIN_HEADER):
        check(not any(v in variables for v in interface.CALIBRATED_VARIABLES) and head[1].startswith("# why: ")
              and len(head[1]) > 20, f"{os.path.relpath(path, ROOT)} is a stand-in: no compaction stress, "
                                     f"and the reason ({head[1][:60]}...)")
        continue
    missing = [v for v in interface.FRAGMENT_VARIABLES + interface.CALIBRATED_VARIABLES if v not in variables]
    check(not missing, f"{os.path.relpath(path, ROOT)} has every variable of a calibrated fragment "
                       f"(missing: {missing})")
from clay_workflow.study.matrix import SOILS
have = {os.path.basename(p)[:-len(".liggghts")] for p in calibrated}
check(set(SOILS) <= have, f"input/soils/calibrated/ has a fragment for every soil of the runner's matrix "
                          f"(missing: {sorted(set(SOILS) - have)})")

# 4. every fragment variable a deck uses is one clay-soil writes, or a calibrated or an option
#    fragment adds, or the decks' contact model makes
variables, _ = read_fragment(os.path.join(ROOT, "input", "soils", "hardpan.liggghts"))
variables = dict(variables, **{v: 0 for v in interface.CALIBRATED_VARIABLES + interface.OPTION_VARIABLES
                                 + interface.DECK_VARIABLES})
for deck in sorted(glob.glob(os.path.join(ROOT, "input", "**", "*.liggghts"), recursive=True)):
    if os.sep + "soils" + os.sep in deck:
        continue
    used = set(re.findall(r"(?:\$\{|v_)(clay[A-Z]\w*)", open(deck).read()))
    unknown = sorted(u for u in used if u not in variables)
    check(not unknown, f"{os.path.relpath(deck, ROOT)} uses only fragment variables clay-soil, a calibration or an option writes "
                       f"(unknown: {unknown})")
finish()
