"""Where a soil bin's build spends its time, phase by phase, read off the bin's LIGGGHTS log.

The bin deck (input/soilbin/soilbin.liggghts) runs its phases as loops of short runs, each
followed by a print that names the phase ("soil-bin:settling-soil: kinetic energy ...",
"soil-bin:compacting-soil: platen force ..."), and a few single runs between them (the hold,
the lift-off, the last settling). Each run's 'Loop time' block gives its wall time and steps;
a run is put in the phase whose print follows it before the next run starts, and a run
without one (a single run) in the phase before it. The bin's time per phase is what the
bin's speed is judged on (bench/README.md, the bin)."""
import csv
import os
import re

from ..io.cli import UserError
from .segment_cost import run_blocks

TOOL = "bin_phases"
# a phase's print: "soil-bin:NAME: ..." (the deck's settle and press loops) or "soil bin: ..."
PHASE = re.compile(r"^(soil-bin:[\w-]+|soil bin):", re.M)


def phases(text):
    """[(phase, runs, steps, loop_s)] of a bin's log, in the order the phases first ran."""
    chunks = re.split(r"^(?=Loop time of )", text, flags=re.M)
    blocks = run_blocks(text)
    before = PHASE.findall(chunks[0])
    names, current = [], before[-1] if before else "setup"
    for chunk in chunks[1:]:
        # the phase printed after this run (before the next one), or the one before it
        after = PHASE.findall(chunk)
        names.append(after[0] if after else current)
        current = after[-1] if after else current
    order, table = [], {}
    for name, b in zip(names, blocks):
        if name not in table:
            order.append(name)
            table[name] = [0, 0, 0.0]
        table[name][0] += 1
        table[name][1] += b["steps"]
        table[name][2] += b["loop_s"]
    return [(n, *table[n]) for n in order]


def main(argv=None):
    from ..io.cli import run_main
    return run_main(TOOL, _main, argv)


def _main(argv):
    from ..io.cli import Parser, refuse
    ap = Parser(prog=TOOL, description="Where a soil bin's build spent its time: the wall time and "
                "steps of each phase (settling, compacting, demoulding, ...) from the bin's log.lammps.")
    ap.add_argument("bin", help="a bin folder of the runner (OUT/bins/NAME) with log.lammps")
    ap.add_argument("--csv", help="write the table here too (a .csv in an existing folder)")
    a = ap.parse_args(argv)
    log = os.path.join(a.bin, "log.lammps")
    if not os.path.isdir(a.bin):
        refuse(TOOL, "bin", a.bin, "no such folder")
    if not os.path.exists(log):
        refuse(TOOL, "bin", a.bin, "has no log.lammps (not a bin folder, or its build has not started)")
    if a.csv and (not a.csv.endswith(".csv") or not os.path.isdir(os.path.dirname(os.path.abspath(a.csv)))):
        refuse(TOOL, "--csv", a.csv, "must be a .csv in an existing folder")
    rows = phases(open(log, errors="replace", encoding="utf-8").read())
    if not rows:
        raise UserError(f"{TOOL}: bin = {a.bin}: its log.lammps has no finished run yet")
    total = sum(r[3] for r in rows)
    print(f"{'phase':42s} {'runs':>5s} {'steps':>9s} {'loop s':>9s} {'share':>6s}")
    for name, runs, steps, loop_s in rows:
        print(f"{name:42s} {runs:5d} {steps:9d} {loop_s:9.1f} {100 * loop_s / total:5.1f}%")
    print(f"{'all':42s} {sum(r[1] for r in rows):5d} {sum(r[2] for r in rows):9d} {total:9.1f}")
    if a.csv:
        with open(a.csv, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["phase", "runs", "steps", "loop_s"])
            w.writerows(rows)
    return 0
