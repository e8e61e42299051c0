#!/usr/bin/python3
"""tillage_runner.py --slurm --dry-run writes and prints the SLURM job arrays
for the paper's matrix (bins, pulls, report, chained by dependencies) and runs
nothing."""
import os
import subprocess
import sys
import tempfile

from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = os.path.join(work_dir("tillage-slurm"), "m")
p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "tillage_runner.py"), "--slurm", "--dry-run",
                    "--out", out, "--np-per-case", "4", "--scale", "0.5", "--speed", str(2.0 / 60.0),
                    "--pull-var", "stepsPerContact=10", "--seed", "2", "--compaction", "2",
                    "--mass-scale", "4", "--soils", os.path.join(ROOT, "input", "soils")],
                   capture_output=True, text=True)
print(p.stdout, p.stderr)
d = os.path.join(out, "slurm")
text = {n: open(os.path.join(d, f"{n}.sh")).read() if os.path.exists(os.path.join(d, f"{n}.sh")) else ""
        for n in ("bins", "cases", "report", "submit")}
checks = [
    (p.returncode == 0, "exit status 0"),
    ("#SBATCH --array=0-5" in text["bins"],
     "one bin task per soil state (4) and one for each of the spread cases' bins of the next two seeds"),
    (text["bins"].count("--bins-only") == 6, "the bin tasks only build bins"),
    ("--cases chisel:hard-dry:3,knife:hard-dry:3 --bins-only" in text["bins"]
     and "--cases chisel:hard-dry:4,knife:hard-dry:4 --bins-only" in text["bins"],
     "the spread cases' bins: hard-dry, seeds 3 and 4 (--seed 2 + 1, + 2)"),
    ("#SBATCH --array=0-10" in text["cases"],
     "one pull task per case of the matrix (7) and the spread cases in two more seeds (4)"),
    ("--cases combined:hardpan:2 --no-report" in text["cases"], "a task per case, e.g. combined:hardpan:2"),
    ("#SBATCH --ntasks=4" in text["cases"], "each case gets --np-per-case ranks"),
    (f"--speed {2.0 / 60.0!r}" in text["cases"], "the speed goes to the tasks unrounded"),
    ("--scale 0.5" in text["cases"] and "--compaction 2.0" in text["cases"], "the scale and compaction go too"),
    ("--pull-var stepsPerContact=10" in text["cases"] and "--seed 2" in text["cases"],
     "the pull variables and the bin seed go too"),
    ("--mass-scale 4.0" in text["cases"], "the density scaling goes too"),
    (f"--soils {os.path.join(ROOT, 'input', 'soils')}" in text["cases"], "the soil fragments' folder goes too"),
    ("--dependency=afterok:$bins" in text["submit"], "the pulls wait for the bins"),
    ("--dependency=afterok:$pulls" in text["submit"], "the report waits for the pulls"),
    (not os.path.exists(os.path.join(out, "bins")), "nothing ran"),
]
# a soil state without a fragment in --soils is an error before anything runs
empty = tempfile.mkdtemp()
bad = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "tillage_runner.py"), "--cases", "chisel:hard-dry",
                      "--soils", empty, "--out", out + "-bad", "--exe", "/bin/true"], capture_output=True, text=True)
checks.append((bad.returncode == 2 and f"has no soil fragment {empty}/hard-dry.liggghts" in bad.stderr
               and not os.path.exists(out + "-bad"), f"a missing fragment is refused: {bad.stderr.strip()[-100:]!r}"))
for ok, w in checks:
    check(ok, w)
finish()
