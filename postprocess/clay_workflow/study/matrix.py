"""The study's cases and where they live: the paper's tool/soil matrix and its spread cases,
the names of their bins and case folders, the soil fragments they read. Read by the runner,
the experiments, the report and the status; imports nothing of theirs."""
import json
import os
import re

from ..io.cli import refuse
from ..io.paths import ROOT

SOILS = ("soft-wet", "friable", "hard-dry", "hardpan")
TOOLS = ("cultivator", "chisel", "knife", "combined")
# the paper's matrix: (tool, soil)
MATRIX = [("cultivator", "soft-wet"), ("cultivator", "friable"), ("cultivator", "hard-dry"),
          ("chisel", "hard-dry"), ("knife", "hard-dry"),
          ("combined", "hard-dry"), ("combined", "hardpan")]
# and two of them again in bins of the next SPREAD_SEEDS seeds (insertion and radius
# assignment): the run-to-run spread against which the report judges the findings'
# differences; with three seeds in all it is a standard deviation (findings.seed_spread)
SPREAD = [("chisel", "hard-dry"), ("knife", "hard-dry")]
SPREAD_SEEDS = 2


def tool_info():
    with open(os.path.join(ROOT, "meshes", "tools.json"), encoding="utf-8") as f:
        return json.load(f)


def tool_mesh(args, tool):
    """The mesh (meshes/<mesh>.stl, tools.json) the case of `tool` is pulled with: the tool's
    own, or the one a targeted experiment's variant puts in its place (args.tool_meshes)."""
    return (getattr(args, "tool_meshes", None) or {}).get(tool, tool)


def deck_default(path, name):
    """The default of an 'index' variable of a deck: the decks own their defaults."""
    for line in open(os.path.join(ROOT, path), encoding="utf-8"):
        m = re.match(rf"variable\s+{name}\s+index\s+(\S+)", line)
        if m:
            return float(m.group(1))
    raise RuntimeError(f"tillage_runner: no 'variable {name} index' in {path}")


# the bound on the bins' compaction stress / q_u: the shared preparation's (docs/calibration.md)
COMPACTION_FACTOR = deck_default("input/common/compaction.liggghts", "compactionFactor")


def bin_dir(out, soil, scale, compaction=COMPACTION_FACTOR, seed=0, length=1.0):
    """A bin per soil state, scale, compaction, seed and length factor (defaults are not in
    the name)."""
    tag = "" if compaction == COMPACTION_FACTOR else f"-c{compaction:g}"
    tag += "" if seed == 0 else f"-seed{seed}"
    tag += "" if length == 1.0 else f"-len{length:g}"
    return os.path.join(out, "bins", f"{soil}-s{scale:g}{tag}")


def bin_length_of(folder):
    """The length factor a bin folder's name carries (bin_dir's '-lenF'; 1 without it)."""
    m = re.search(r"-len([0-9.]+)$", os.path.normpath(folder))
    return float(m.group(1)) if m else 1.0


def args_bin_dir(args, soil, seed):
    """The bin of a case of this run: bin_dir with the run's scale, compaction and length, in
    its OUT or in args.bins_out (a targeted experiment's variant that pulls through the
    baseline's bins)."""
    return bin_dir(getattr(args, "bins_out", None) or args.out, soil, args.scale, args.compaction, seed,
                   args.bin_length)


def fragment(args, soil):
    """The soil fragment of a soil state's pulls: <soil>.liggghts in --soils."""
    return os.path.join(args.soils, f"{soil}.liggghts")


def bin_fragment(args, soil):
    """The soil fragment a bin is built from: the pull's, or <soil>.liggghts in args.bin_soils
    (a variant that changes the pull only)."""
    return os.path.join(getattr(args, "bin_soils", None) or args.soils, f"{soil}.liggghts")


def case_name(args, tool, soil, seed):
    """OUT/cases/<name>: TOOL-SOIL, and -seedN for a bin of another seed than the run's."""
    return f"{tool}-{soil}" + ("" if seed == args.seed else f"-seed{seed}")


def parse_cases(spec, seed=0):
    """(tool, soil, bin seed) of every case: 'all' (default) is the paper's matrix in a bin of
    the run's seed and the spread cases in bins of the next SPREAD_SEEDS; TOOL:SOIL[:SEED]."""
    if spec in (None, "all"):
        return [(t, s, seed) for t, s in MATRIX] + [(t, s, seed + k) for k in range(1, SPREAD_SEEDS + 1)
                                                     for t, s in SPREAD]
    cases = []
    for item in spec.split(","):
        parts = item.split(":")
        if len(parts) not in (2, 3):
            refuse("tillage_runner", "--cases", repr(item), "a case is TOOL:SOIL or TOOL:SOIL:SEED")
        tool, soil = parts[:2]
        if tool not in TOOLS:
            refuse("tillage_runner", "--cases", repr(item), f"unknown tool '{tool}' (known: {', '.join(TOOLS)})")
        if soil not in SOILS:
            refuse("tillage_runner", "--cases", repr(item), f"unknown soil '{soil}' (known: {', '.join(SOILS)})")
        if len(parts) == 3 and not re.fullmatch(r"\d+", parts[2]):
            refuse("tillage_runner", "--cases", repr(item), "the bin seed must be a whole number >= 0")
        cases.append((tool, soil, int(parts[2]) if len(parts) == 3 else seed))
    return cases


def by_bin(cases):
    """The cases grouped by their bin (soil and seed), the bin with the most cases first (ties in
    the order the bins first appear), each group in the given order: a study run one case
    after another builds each bin once and pulls its cases after it."""
    groups = {}
    for c in cases:
        groups.setdefault((c[1], c[2]), []).append(c)
    ordered = sorted(groups.values(), key=len, reverse=True)  # sorted() is stable
    return [c for g in ordered for c in g]
