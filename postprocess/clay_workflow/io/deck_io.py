"""Reads what the decks and clay-soil write: soil fragments ('variable NAME equal VALUE'
lines and 'fix property/global' matrices), the info files of a soil bin and of a pull, and
the CSV files of the decks' fix print. The names it expects are those of interface.py; a
file that lacks one is an error that names the file, the name and the deck that writes it.
"""
import csv
import os
import re

from .interface import (BIN_INFO, BIN_INFO_WRITER, CALIBRATED_VARIABLES, CSV_COLUMNS, CSV_WRITERS,
                        FIX_PREFIX_VARIABLE, PULL_START, PULL_START_WRITER, STANDIN_HEADER)


def read_fragment(path):
    """Returns ({variable: value}, {property: list of rows or list of values}); numbers are
    floats, the value of a 'string' variable is a str."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such soil fragment (clay-soil --liggghts writes one)")
    text = open(path, encoding="utf-8").read().replace("&\n", " ")
    variables, props = {}, {}
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        m = re.match(r"variable\s+(\S+)\s+(equal|string)\s+(\S+)$", line)
        if m:
            variables[m.group(1)] = float(m.group(3)) if m.group(2) == "equal" else m.group(3)
            continue
        m = re.match(r"fix\s+\S+\s+\S+\s+property/global\s+(\S+)\s+(peratomtypepair|peratomtype|scalar)\s+(.*)$", line)
        if m:
            name, layout, rest = m.group(1), m.group(2), m.group(3).split()
            if layout == "peratomtypepair":
                n = int(rest[0])
                vals = [float(v) for v in rest[1:1 + n * n]]
                props[name] = [vals[i * n:(i + 1) * n] for i in range(n)]
            else:
                props[name] = [float(v) for v in rest]
    return variables, props


def calibration_status(path):
    """'calibrated' for a fragment that carries its state's compaction stress (written by the
    calibration), 'stand-in' for a state that could not be calibrated (input/soils/calibrated/,
    headed by the reason), 'uncalibrated' for clay-soil's fragments (input/soils/)."""
    variables, _ = read_fragment(path)
    if all(name in variables for name in CALIBRATED_VARIABLES):
        return "calibrated"
    with open(path, encoding="utf-8") as f:
        return "stand-in" if f.readline().startswith(STANDIN_HEADER) else "uncalibrated"


def fix_prefix(path):
    """The prefix of a fragment's property fixes, as the fragment states it."""
    variables, _ = read_fragment(path)
    if FIX_PREFIX_VARIABLE not in variables:
        raise ValueError(f"{path}: no '{FIX_PREFIX_VARIABLE}' variable: written by an older clay-soil; "
                         "regenerate it (scripts/make-soil-states.sh for input/soils/)")
    return variables[FIX_PREFIX_VARIABLE]


def property_line(name, matrix, prefix, new_id="cal"):
    """Lines that replace a fragment's fix for property 'name': the fragment's fix
    (<prefix><name>, prefix from fix_prefix) is removed and one with a new ID defined,
    so that the log shows which values are in effect."""
    n = len(matrix)
    rows = " &\n   ".join(" ".join(f"{v:.8g}" for v in row) for row in matrix)
    return (f"unfix {prefix}{name}\n"
            f"fix {new_id}_{name} all property/global {name} peratomtypepair {n} &\n   {rows}\n")


def read_deck_variables(path, required=(), writer="the deck that ran before"):
    """The 'variable NAME equal VALUE' (a float) and 'variable NAME string VALUE' (a str) lines
    of a file a deck wrote. A missing file, or one without a required name, is an error that
    names the file, the names and the writer."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: missing (written by {writer})")
    info = {}
    for line in open(path, encoding="utf-8"):
        w = line.split()
        if len(w) == 4 and w[0] == "variable":
            info[w[1]] = float(w[3]) if w[2] == "equal" else w[3]
    missing = [k for k in required if k not in info]
    if missing:
        raise ValueError(f"{path}: no {', '.join(missing)}: written by an older {writer}; run it again")
    return info


def read_bin_info(bin_folder):
    """The variables of a soil bin's soilbin_info.liggghts."""
    return read_deck_variables(os.path.join(bin_folder, "soilbin_info.liggghts"), BIN_INFO, BIN_INFO_WRITER)


def read_pull_start(case_folder):
    """The variables a pull wrote when it started (pull_start.liggghts)."""
    return read_deck_variables(os.path.join(case_folder, "pull_start.liggghts"), PULL_START, PULL_START_WRITER)


def read_csv(path, kind):
    """{column: list of floats} of a deck's CSV of the given kind (interface.CSV_COLUMNS);
    a file whose header is not that kind's, or without rows, is an error that names it."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: missing (written by {CSV_WRITERS[kind]})")
    with open(path, encoding="utf-8") as f:
        reader = csv.reader(f)
        header = tuple(next(reader, ()))
        rows = [r for r in reader if r]
    if header != CSV_COLUMNS[kind]:
        raise ValueError(f"{path}: columns {','.join(header)}, expected {','.join(CSV_COLUMNS[kind])} "
                         f"(as {CSV_WRITERS[kind]} writes them)")
    return {k: [float(r[i]) for r in rows] for i, k in enumerate(header)}
