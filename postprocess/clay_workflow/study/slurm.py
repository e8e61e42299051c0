"""SLURM job arrays for the tillage matrix (tillage_runner.py --slurm).

Three jobs, chained by dependencies: an array that builds the soil bins (one
task per soil state), an array that pulls the tools (one task per case, each
under `mpirun -np --np-per-case`) once every bin is built, and one job that
writes the report once every case has finished. Every
task is `tillage_runner.py` itself on one bin or one case, so a task that was
killed (time limit, pre-emption) resumes from its last checkpoint when the
scripts are submitted again, and finished bins and cases are skipped.
"""
import os
import shlex
import sys

from ..io.paths import POSTPROCESS


def _forwarded(args):
    """The runner options every task gets (the same bins, cases and output)."""
    return ["--scale", repr(args.scale), "--travel", repr(args.travel), "--speed", repr(args.speed),
            "--dx-out", repr(args.dx_out), "--dx-dump", repr(args.dx_dump),
            "--dx-checkpoint", repr(args.dx_checkpoint), "--compaction", repr(args.compaction), "--bin-length", repr(args.bin_length),
            "--seed", str(args.seed), "--mass-scale", repr(args.mass_scale),
            "--np-per-case", str(args.np_per_case), "--jobs", "1",
            "--out", args.out, "--exe", args.exe, "--soils", args.soils] + \
        (["--pictures"] if args.pictures else []) + \
        [x for v in args.pull_var for x in ("--pull-var", v)]


def _array(name, items, ntasks, time, log_dir, task_args):
    """A job-array script whose task i runs the runner with task_args(items[i])."""
    runner = shlex.quote(os.path.join(POSTPROCESS, "tillage_runner.py"))
    lines = ["#!/bin/sh", f"#SBATCH --job-name={name}", f"#SBATCH --array=0-{len(items) - 1}",
             f"#SBATCH --ntasks={ntasks}", "#SBATCH --cpus-per-task=1", f"#SBATCH --time={time}",
             f"#SBATCH --output={log_dir}/{name}-%A_%a.out", "set -eu", "case $SLURM_ARRAY_TASK_ID in"]
    for i, item in enumerate(items):
        lines.append(f"  {i}) exec {sys.executable} {runner} " + " ".join(shlex.quote(a) for a in task_args(item))
                     + " ;;")
    lines += ["esac", ""]
    return "\n".join(lines)


def write_slurm(args, cases, bins):
    """Writes OUT/slurm/{bins,cases,report,submit}.sh; returns the submit script's path.
    cases: (tool, soil, bin seed); bins: (soil, seed), one task each."""
    d = os.path.join(args.out, "slurm")
    os.makedirs(d, exist_ok=True)
    fw = _forwarded(args)
    spec = lambda t, s, seed: f"{t}:{s}:{seed}"  # noqa: E731
    by_bin = {b: ",".join(spec(*c) for c in cases if (c[1], c[2]) == b) for b in bins}
    scripts = {
        "bins": _array("clay-bins", bins, args.np_per_case, args.slurm_time, d,
                       lambda b: ["--cases", by_bin[b], "--bins-only"] + fw),
        "cases": _array("clay-pulls", [spec(*c) for c in cases], args.np_per_case, args.slurm_time, d,
                        lambda c: ["--cases", c, "--no-report"] + fw),
    }
    all_cases = ",".join(spec(*c) for c in cases)
    runner = shlex.quote(os.path.join(POSTPROCESS, "tillage_runner.py"))
    scripts["report"] = "\n".join([
        "#!/bin/sh", "#SBATCH --job-name=clay-report", "#SBATCH --ntasks=1", "#SBATCH --time=00:30:00",
        f"#SBATCH --output={d}/clay-report-%j.out", "set -eu",
        f"exec {sys.executable} {runner} --cases {all_cases} " + " ".join(shlex.quote(a) for a in fw), ""])
    for name, text in scripts.items():
        with open(os.path.join(d, f"{name}.sh"), "w", encoding="utf-8") as f:
            f.write(text)
    submit = os.path.join(d, "submit.sh")
    with open(submit, "w", encoding="utf-8") as f:
        f.write("\n".join([
            "#!/bin/sh", "# submits the bins, then the pulls once every bin is built, then the report", "set -eu",
            f"bins=$(sbatch --parsable {d}/bins.sh)",
            f"pulls=$(sbatch --parsable --dependency=afterok:$bins {d}/cases.sh)",
            f"sbatch --dependency=afterok:$pulls {d}/report.sh", ""]))
    os.chmod(submit, 0o755)
    return submit
