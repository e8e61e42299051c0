"""Runs the paper's tillage matrix (sections 2.2, 3.2, 3.3): soil bins for
each soil state, the tool pulls, their metrics, and the report.

  postprocess/tillage_runner.py                       # the whole matrix, full scale
  postprocess/tillage_runner.py --scale 0.4 --travel 0.2 --cases chisel:hard-dry
  postprocess/tillage_runner.py --list
  postprocess/tillage_runner.py --slurm --np-per-case 4 [--dry-run]   # as SLURM job arrays

Independent cases run side by side (--jobs processes, each case under
`mpirun -np --np-per-case`). Soil bins are built once per (soil, scale) and
reused; finished cases are skipped; a case that was killed resumes from its
last checkpoint and its CSV parts are merged into one that matches an
uninterrupted run. An unknown tool, soil or case is an error before anything
runs. Output: OUT/bins/<soil>-s<scale>[-seedN][-lenF]/, OUT/cases/<tool>-<soil>[-seedN]/
(forces.csv, VTK dumps, summary.json, plots) and OUT/report.md, which covers every
case finished in OUT (a study may run its cases over several sessions).
"""
import concurrent.futures
import glob
import hashlib
import json
import os
import re
import subprocess
import time

from ..io.cli import refuse, run_main
from ..io.deck_io import calibration_status
from ..io.interface import CSV_COLUMNS
from ..io.liggghts import mpirun_command, run_logged
from ..io.paths import ROOT
from .matrix import (args_bin_dir, bin_fragment, by_bin, case_name, fragment,
                     parse_cases, tool_info, tool_mesh)
from .runner_arguments import TOOL, check as check_arguments, check_run_executable, parser
from .segment_cost import append_segment
from .restore import check_restored, check_restored_in, is_restored, restore_case, source_of


def mpirun(exe, np_, args, cwd, log):
    return run_logged(mpirun_command(exe, np_, args), cwd, log)


def fragment_hash(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def wall_record(seconds, ranks):
    """A line of wall_s.txt / build_wall_s.txt: the wall time (s), the ranks, and the machine's
    load averages at the end (1, 5, 15 min), so that a time is read with how busy the host was."""
    load = open("/proc/loadavg", encoding="utf-8").read().split()[:3] if os.path.exists("/proc/loadavg") else []
    return f"{seconds:.1f} {ranks} {' '.join(load)}\n"


def processor_grids(folder):
    """The MPI processor grids ("PXxPYxPZ") a case's segments ran on, as LIGGGHTS printed them
    to its screen.txt (appended by every segment; the pull deck's px and py choose the grid,
    `processors * * 1` by default), sorted; None when nothing was recorded."""
    path = os.path.join(folder, "screen.txt")
    if not os.path.exists(path):
        return None
    grids = re.findall(r"^\s*(\d+) by (\d+) by (\d+) MPI processor grid", open(path, encoding="utf-8").read(), re.M)
    return sorted({"x".join(g) for g in grids}) or None


def build_bin(args, soil, seed):
    folder = args_bin_dir(args, soil, seed)
    # the fragment a bin was built from: a bin is reused only with the same one
    stamp = os.path.join(folder, "fragment.sha256")
    if os.path.exists(os.path.join(folder, "soilbin.restart")):
        info = open(os.path.join(folder, "soilbin_info.liggghts"), encoding="utf-8").read()
        if "binDemoulded" not in info:
            raise RuntimeError(f"soil bin {folder} was built by an older preparation (not "
                               "demoulded, docs/calibration.md): delete it or use another --out")
        if not os.path.exists(stamp):
            raise RuntimeError(f"soil bin {folder} does not say which soil fragment it was built from "
                               "(built before the runner recorded it): delete it or use another --out")
        if open(stamp, encoding="utf-8").read().split()[0] != fragment_hash(bin_fragment(args, soil)):
            raise RuntimeError(f"soil bin {folder} was built from another soil fragment than "
                               f"{bin_fragment(args, soil)}: delete it or use another --out")
        return folder
    os.makedirs(folder, exist_ok=True)
    with open(stamp, "w", encoding="utf-8") as f:
        f.write(f"{fragment_hash(bin_fragment(args, soil))}  {bin_fragment(args, soil)}\n")
    t0 = time.time()
    status = calibration_status(bin_fragment(args, soil))
    how = ("to its compaction stress" if status == "calibrated" else f"to the bound {args.compaction:g} q_u")
    print(f"[bin] {soil}, scale {args.scale:g}: filling, settling, compacting (the one preparation: "
          f"{status} fragment, pressed {how})", flush=True)
    rc = mpirun(args.exe, args.np_per_case, ["-in", "input/soilbin/soilbin.liggghts", "-echo", "none",
                                   "-log", os.path.join(folder, "log.lammps"),
                                   "-var", "soil", bin_fragment(args, soil),
                                   "-var", "scale", str(args.scale), "-var", "out", folder,
                                   "-var", "compactionFactor", str(args.compaction),
                                   "-var", "seed", str(seed), "-var", "binLengthFactor", str(args.bin_length)],
                ROOT, os.path.join(folder, "screen.txt"))
    if rc != 0 or not os.path.exists(os.path.join(folder, "soilbin.restart")):
        raise RuntimeError(f"soil bin {soil} failed: see {folder}/log.lammps")
    with open(os.path.join(folder, "build_wall_s.txt"), "w", encoding="utf-8") as f:
        f.write(wall_record(time.time() - t0, args.np_per_case))
    return folder


def checkpoints(folder):
    files = glob.glob(os.path.join(folder, "checkpoint.*.restart"))
    return sorted(files, key=lambda f: int(re.findall(r"checkpoint\.(\d+)\.restart$", f)[0]))


def parts(folder):
    """The segments' CSV files, forces_from<first step>.csv, in step order."""
    files = glob.glob(os.path.join(folder, "forces_from*.csv"))
    return sorted(files, key=lambda f: int(re.findall(r"forces_from(\d+)\.csv$", f)[0]))


def step_of(checkpoint):
    return int(re.findall(r"checkpoint\.(\d+)\.restart$", checkpoint)[0])


def merge_parts(folder):
    """forces.csv from the segments' parts, in step order (a row printed twice
    at a segment boundary is kept once)."""
    rows, header = {}, None
    for path in parts(folder):
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
        if not lines:
            continue
        header = lines[0]
        for line in lines[1:]:
            if line.strip():
                rows[int(line.split(",")[0])] = line
    with open(os.path.join(folder, "forces.csv"), "w", encoding="utf-8") as f:
        f.write((header or ",".join(CSV_COLUMNS["forces"])) + "\n")
        for s in sorted(rows):
            f.write(rows[s] + "\n")


def check_case_bin(folder, bfolder):
    """A case folder holds the pull through one bin: a later call that asks for another bin
    (another --seed, --scale, --compaction or --bin-length, which name the bins, not the cases) must not
    skip to the earlier result or resume it in the other bin, under the new bin's label.
    bin.txt is the bin the pull started from (pull.liggghts writes it); the bin's folder name
    (bin_dir: soil, scale, compaction, seed, length) says which bin it is, so only that is compared."""
    record = os.path.join(folder, "bin.txt")
    if not os.path.exists(record):
        return
    pulled_in = open(record, encoding="utf-8").read().strip()
    if os.path.basename(os.path.normpath(pulled_in)) != os.path.basename(os.path.normpath(bfolder)):
        raise SystemExit(f"tillage_runner: {folder} is the pull through the bin {pulled_in}; this run asks "
                         f"for the bin {bfolder} (another --seed, --scale, --compaction or --bin-length): give it "
                         "another --out")


def run_case(args, tool, soil, seed):
    name = case_name(args, tool, soil, seed)
    folder = os.path.join(args.out, "cases", name)
    os.makedirs(folder, exist_ok=True)
    check_case_bin(folder, args_bin_dir(args, soil, seed))
    if is_restored(folder):
        # taken back from the study's published folder (--restore): not pulled, metrics as published
        summary = check_restored(folder)
        print(f"[case] {name}: restored from {source_of(folder)}, mean draft {summary['draft_mean_N']:.3g} N",
              flush=True)
        return name, summary
    if os.path.exists(os.path.join(folder, "done")):
        print(f"[case] {name}: finished earlier, skipped", flush=True)
    else:
        bfolder = args_bin_dir(args, soil, seed)
        mesh = tool_mesh(args, tool)
        depth = tool_info()[mesh]["working_depth_m"]
        width = tool_info()[mesh]["working_width_m"]
        common = ["-in", "input/tillage/pull.liggghts", "-echo", "none",
                  "-log", os.path.join(folder, "log.lammps"),
                  "-var", "bin", bfolder, "-var", "soil", fragment(args, soil),
                  "-var", "tool", mesh, "-var", "out", folder, "-var", "toolDepth", str(depth),
                  "-var", "toolWidth", str(width),
                  "-var", "travel", str(args.travel * args.scale), "-var", "speed", str(args.speed),
                  "-var", "dxDump", str(args.dx_dump * args.scale),
                  "-var", "dxCheckpoint", str(args.dx_checkpoint * args.scale),
                  "-var", "dxOut", str(args.dx_out * args.scale),
                  "-var", "massScale", str(args.mass_scale)]
        for name_value in args.pull_var:
            common += ["-var"] + name_value.split("=", 1)
        # one LIGGGHTS process per segment, from the bin or the last checkpoint
        # (pull.liggghts); a killed case goes on from its last checkpoint
        while not os.path.exists(os.path.join(folder, "done")):
            # OUT/STOP pauses the runner between segments, where nothing is lost (the study's
            # OUT for a targeted experiment's variant, whose own OUT is inside it)
            stop = os.path.join(getattr(args, "study_out", args.out), "STOP")
            if os.path.exists(stop):
                print(f"[case] {name}: {stop} exists: stopped before the next segment "
                      "(remove it and start the runner again to go on)", flush=True)
                return name, None
            ck = checkpoints(folder)
            segment = list(common)
            last = step_of(ck[-1]) if ck else -1
            # parts of segments started after the newest checkpoint were cut short
            for f in parts(folder):
                if int(re.findall(r"forces_from(\d+)\.csv$", f)[0]) > last >= 0:
                    os.remove(f)
            if ck:
                segment += ["-var", "resume", "1", "-var", "checkpoint", ck[-1]]
                print(f"[case] {name}: from the checkpoint at step {last}", flush=True)
            else:
                for f in parts(folder):
                    os.remove(f)
                print(f"[case] {name}: pulling", flush=True)
            t0 = time.time()
            rc = mpirun(args.exe, args.np_per_case, segment, ROOT, os.path.join(folder, "screen.txt"))
            wall = time.time() - t0
            # the pull's wall time, summed over its segments (kept across resumes),
            # with the machine's load average at the segment's end
            with open(os.path.join(folder, "wall_s.txt"), "a", encoding="utf-8") as f:
                f.write(wall_record(wall, args.np_per_case))
            now = checkpoints(folder)
            moved_on = os.path.exists(os.path.join(folder, "done")) or (now and step_of(now[-1]) > last)
            if rc != 0 or not moved_on:
                raise RuntimeError(f"case {name} failed: see {folder}/log.lammps")
            # the segment's timing and neighbour statistics, before the next segment's log
            # replaces this one's (a pull whose cost grows is read off them, bench/README.md)
            append_segment(folder, os.path.join(folder, "log.lammps"), wall)
            for old in now[:-1]:  # only the newest is needed to go on
                os.remove(old)
        merge_parts(folder)
    from ..tillage.metrics import case_metrics
    summary = case_metrics(folder, tool, soil, args.scale, args.travel, fragment(args, soil),
                           mesh=tool_mesh(args, tool))
    segments = [line.split() for line in open(os.path.join(folder, "wall_s.txt"), encoding="utf-8")] \
        if os.path.exists(os.path.join(folder, "wall_s.txt")) else []
    summary["wall_s"] = round(sum(float(w[0]) for w in segments), 1) if segments else None
    summary["ranks"] = sorted({int(w[1]) for w in segments}) if segments else None
    summary["processor_grids"] = processor_grids(folder)
    summary["seed"] = seed
    bwall = os.path.join(args_bin_dir(args, soil, seed), "build_wall_s.txt")
    summary["bin_wall_s"] = float(open(bwall, encoding="utf-8").read().split()[0]) if os.path.exists(bwall) else None
    with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1)
    print(f"[case] {name}: mean draft {summary['draft_mean_N']:.3g} N", flush=True)
    picture = os.path.join(folder, "paraview.png")
    if args.pictures and not os.path.exists(picture):
        # the report shows it; a render that fails is an error, not a missing picture
        from ..tillage.paraview_render import case_picture
        case_picture(folder, picture)
        print(f"[case] {name}: {picture}", flush=True)
    return name, summary


def jobs_of(args):
    """Cases side by side: --jobs, or as many as the cores hold at --np-per-case ranks."""
    return args.jobs or max(1, (os.cpu_count() or 1) // args.np_per_case)


def run_tasks(tasks, jobs, bins_only=False):
    """Builds the bins of tasks [(runner options, (tool, soil, seed))], each bin folder once,
    then pulls the cases, `jobs` at a time, in one pool: runs of different options (the
    targeted experiments' variants) share the cores, where a pool per variant left one idle
    behind a variant of one case. 0, or 3 when OUT/STOP paused a case (the report waits)."""
    bins = {}
    for a, (t, s, seed) in tasks:
        # a restored case (--restore) needs no bin: nothing is pulled through it
        if not is_restored(os.path.join(a.out, "cases", case_name(a, t, s, seed))):
            bins.setdefault(args_bin_dir(a, s, seed), (a, s, seed))
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(lambda b: build_bin(*b), [bins[k] for k in sorted(bins)]))
        # a bin built (or found) for a new case is the one its restored cases were pulled through
        check_restored_in(sorted({a.out for a, _ in tasks}))
        if bins_only:
            return 0
        results = list(pool.map(lambda t: run_case(t[0], *t[1]), tasks))
    return 3 if any(summary is None for _, summary in results) else 0


def run_cases(args, cases):
    """Builds the cases' bins, then pulls the cases, --jobs at a time (run_tasks)."""
    return run_tasks([(args, c) for c in cases], jobs_of(args), args.bins_only)


def restore_tasks(tasks, source, out):
    """--restore FROM: every case of the tasks [(runner options, (tool, soil, seed))] that its
    OUT does not hold finished and FROM (a study's published folder: publish.py keeps OUT's
    layout, so OUT/x is FROM/x) does is copied into its OUT and counts as finished
    (restore.py); the labels of those restored."""
    def published(path):
        return os.path.join(source, os.path.relpath(path, out))
    restored = []
    for a, (tool, soil, seed) in tasks:
        folder = os.path.join(a.out, "cases", case_name(a, tool, soil, seed))
        if os.path.exists(os.path.join(folder, "done")) or \
                not os.path.exists(os.path.join(published(folder), "summary.json")):
            continue  # finished here, or nothing to restore (a pull under way here goes on)
        if os.path.exists(folder) and os.listdir(folder):
            raise SystemExit(f"tillage_runner: --restore: {folder} holds a pull under way and {published(folder)} "
                             "the case finished: delete one of them")
        bfolder = args_bin_dir(a, soil, seed)
        settings = {"scale": a.scale, "travel_m": a.travel * a.scale, "mass_scale": a.mass_scale}
        if restore_case(published(folder), published(bfolder), folder, bfolder,
                        fragment_hash(bin_fragment(a, soil)), settings):
            restored.append(os.path.relpath(folder, out))
            print(f"[case] {os.path.relpath(folder, out)}: restored from {published(folder)}", flush=True)
    return restored


def study_order(args, cases):
    """The order a study runs its cases one after another: a case under way in OUT (a
    checkpoint of it there) first, to finish what has cost the most, then by_bin."""
    def under_way(c):
        folder = os.path.join(args.out, "cases", case_name(args, *c))
        return bool(checkpoints(folder)) and not os.path.exists(os.path.join(folder, "done"))
    ordered = by_bin(cases)
    return [c for c in ordered if under_way(c)] + [c for c in ordered if not under_way(c)]


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    args = parser("Run the paper's tillage matrix.", __doc__).parse_args(argv)
    check_arguments(args)
    cases = parse_cases(args.cases, args.seed)
    args.out = os.path.abspath(args.out)
    if args.experiments:
        from .experiments import planned_runs, run_experiments, select
        chosen = select(args.experiments)
        # (label, the variant's runner options, tool, soil, seed) of every run
        runs = [(f"{variant}/{case_name(vargs, t, s, seed)}", vargs, t, s, seed)
                for variant, vargs, (t, s, seed) in planned_runs(args, chosen)]
    else:
        runs = [(case_name(args, t, s, seed), args, t, s, seed) for t, s, seed in cases]
    if args.list:
        for label, vargs, t, s, seed in runs:
            print(f"{t}:{s}:{seed}" if not args.experiments else
                  f"{label} {t}:{s}:{seed} scale {vargs.scale:g} bin-length {vargs.bin_length:g} "
                  f"soils {vargs.soils} out {vargs.out} bin {args_bin_dir(vargs, s, seed)}"
                  + (f" mesh {tool_mesh(vargs, t)}" if tool_mesh(vargs, t) != t else ""))
        return 0
    if args.status:
        from .status import status_lines
        print("\n".join(status_lines(
            [(label, os.path.join(vargs.out, "cases", case_name(vargs, t, s, seed)), args_bin_dir(vargs, s, seed))
             for label, vargs, t, s, seed in runs], args.travel * runs[0][1].scale)))
        return 0
    if args.publish:
        from .publish import publish
        from .findings import finished_cases
        from .report import write_report
        write_report(args.out, finished_cases(args.out), args.scale, args.compare_with)
        print(f"published {publish(args.out, os.path.abspath(args.publish))} files to {args.publish}")
        return 0
    args.exe = os.path.abspath(args.exe)
    check_run_executable(args)
    if args.experiments:
        restore = (lambda tasks: restore_tasks(tasks, os.path.abspath(args.restore), args.out)) \
            if args.restore else None
        return run_experiments(args, chosen, run_tasks, jobs_of(args), restore)
    args.soils = os.path.abspath(args.soils)
    missing = sorted({fragment(args, s) for _, s, _ in cases if not os.path.exists(fragment(args, s))})
    if missing:
        refuse(TOOL, "--soils", args.soils, f"has no soil fragment {', '.join(missing)}")
    if args.restore:
        restore_tasks([(args, c) for c in cases], os.path.abspath(args.restore), args.out)
    if args.slurm:
        bins = sorted({(s, seed) for _, s, seed in cases})
        from .slurm import write_slurm
        submit = write_slurm(args, cases, bins)
        folder = os.path.dirname(submit)
        if args.dry_run:
            for name in ("bins", "cases", "report", "submit"):
                print(f"==> {folder}/{name}.sh\n" + open(os.path.join(folder, f"{name}.sh"), encoding="utf-8").read())
            return 0
        return subprocess.run(["sh", submit], check=False).returncode
    rc = run_cases(args, cases)
    if rc or args.bins_only:
        return rc
    if not args.no_report:
        from .findings import finished_cases
        from .report import write_report
        # every case finished in OUT so far (a study runs its cases over several sessions)
        path = write_report(args.out, finished_cases(args.out), args.scale, args.compare_with)
        print(f"report: {path}")
    return 0
