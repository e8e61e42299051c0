#!/usr/bin/python3
"""Tier 3: the shared preparation's servo press (input/common/press.liggghts)
stops with an error that names its force and npressMax when the platen does
not reach the compaction force in time: here a coarse UCS specimen (4 mm
spheres) given two chunks (-var npressMax 2), where the default of the
fragment lets it finish.

usage: press_runs_out.py build/liggghts-clay
"""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = tempfile.mkdtemp(prefix="clay-press-")
p = subprocess.run([sys.argv[1], "-in", "input/ucs/ucs.liggghts", "-var", "r", "0.004", "-var", "out", out,
                    "-var", "compress", "0", "-var", "npressMax", "2", "-echo", "none", "-log", "none"],
                   cwd=ROOT, capture_output=True, text=True, errors="replace")
text = p.stdout + p.stderr
ok = (p.returncode != 0 and "UCS: compacting: the platen did not reach the compaction force" in text
      and "in 2 x" in text and "raise npressMax" in text
      and not os.path.exists(os.path.join(out, "specimen.restart")))
print(("ok   " if ok else "FAIL ") + "a press that runs out of chunks stops with an error naming npressMax "
      "and writes no specimen")
if not ok:
    print(text[-2000:])
sys.exit(0 if ok else 1)
