#!/usr/bin/python3
"""Tier 3: the soil bin's length factor (input/soilbin/soilbin.liggghts, binLengthFactor;
tillage_runner.py --bin-length), cheaply, on decks that stop before the fill:
- binLengthFactor 2 at scale 0.3: the simulation box and the rear wall are at twice the
  paper's length (0.39 m of bin, the box 0.045 m beyond it at each end); the run is then
  stopped by a fragment whose pan top leaves no pan (clayPanTop 0.29 m: the error names it),
  so nothing is filled;
- binLengthFactor 0.5: an error that names binLengthFactor, its unit and range, before the box.

usage: soilbin_length.py build/liggghts-clay
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

from clay_checks import check, finish

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
work = tempfile.mkdtemp(prefix="clay-binlength-")
# the calibrated hard-dry fragment with a pan top that the bin deck rejects after the walls
soil = os.path.join(work, "no-pan.liggghts")
with open(soil, "w") as f:
    f.write(open(os.path.join(ROOT, "input", "soils", "calibrated", "hard-dry.liggghts")).read()
            + "variable clayPanTop delete\nvariable clayPanTop equal 0.29\n")


def bin_deck(factor):
    p = subprocess.run([sys.argv[1], "-in", "input/soilbin/soilbin.liggghts", "-echo", "screen", "-log", "none",
                        "-var", "soil", soil, "-var", "scale", "0.3", "-var", "out", work,
                        "-var", "binLengthFactor", str(factor)],
                       cwd=ROOT, capture_output=True, text=True, errors="replace")
    return p.returncode, p.stdout + p.stderr


rc, text = bin_deck(2)
box = re.search(r"Created orthogonal box = \((\S+) \S+ \S+\) to \((\S+) \S+ \S+\)", text)
# echo shows the line as written and as substituted: the last one is the value
walls = re.findall(r"fix wx1 all wall/gran .* xplane ([-+.\deE]+)\s*$", text, flags=re.M)
wall = float(walls[-1]) if walls else None
check(box is not None and abs(float(box.group(1)) + 0.045) < 1e-9 and abs(float(box.group(2)) - 0.435) < 1e-9,
      f"binLengthFactor 2, scale 0.3: the box spans x {box.groups() if box else None} (-0.045 to 0.435 m)")
check(wall is not None and abs(wall - 0.39) < 1e-9, f"the rear wall at x {wall} m (0.65 x 0.3 x 2 = 0.39)")
check(rc != 0 and "clayPanTop = 0.29 m leaves no pan" in text and not os.path.exists(os.path.join(work, "soilbin.restart")),
      "and the pan top out of range stops the deck before the fill, with an error that names it")
rc, text = bin_deck(0.5)
check(rc != 0 and "binLengthFactor = 0.5 (the bin length over 650 mm x scale, -) must be in [1, 4]" in text
      and "Created orthogonal box" not in text,
      "binLengthFactor 0.5: an error that names it, its unit and range, before the box")
shutil.rmtree(work, ignore_errors=True)
finish()
