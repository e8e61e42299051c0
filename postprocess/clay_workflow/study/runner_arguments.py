"""The options of tillage_runner.py and their checks, all made before anything runs: a user
error is one line naming the option, its value and what is allowed (io/cli.py), so that a
travel longer than the bin, a tool speed of zero or a missing soil fragment is refused before a
bin is built."""
import glob
import os
import re
import shutil

from ..io.cli import Parser, check_executable, check_slurm_time, refuse
from ..io.deck_io import read_deck_variables
from ..io.paths import DEFAULT_EXE, ROOT
from .matrix import COMPACTION_FACTOR

TOOL = "tillage_runner"
# the paper's bin at scale 1 (input/soilbin/bin_size.liggghts, which the bin deck includes)
BIN_SIZE = os.path.join(ROOT, "input", "soilbin", "bin_size.liggghts")
# tillage speeds of the paper's kind: 2 m/min in the paper, a few m/s at most in the field
SPEED_MAX = 5.0


def bin_length_at_scale_1(bin_length_factor):
    """The bin's length at scale 1, m: the paper's (bin_size.liggghts) times --bin-length."""
    return read_deck_variables(BIN_SIZE, ("binLength1",), "input/soilbin/bin_size.liggghts")["binLength1"] \
        * bin_length_factor


def parser(description, epilog):
    ap = Parser(prog=TOOL, description=description, epilog=epilog,
                formatter_class=__import__("argparse").RawDescriptionHelpFormatter)
    ap.add_argument("--cases", help="TOOL:SOIL[:SEED][,...] (default: the paper's matrix in a bin of --seed, "
                                    "and chisel and knife in hard-dry again in bins of --seed + 1 and + 2)")
    ap.add_argument("--scale", type=float, default=1.0, help="bin and tool scale, in (0, 1] (1: 650 x 400 x 300 mm)")
    ap.add_argument("--travel", type=float, default=0.5,
                    help="travel at scale 1, m (scaled), in (0, the bin's length at scale 1 x --bin-length]")
    ap.add_argument("--speed", type=float, default=2.0 / 60.0,
                    help=f"tool speed, m/s, in (0, {SPEED_MAX:g}] (default 2 m/min)")
    ap.add_argument("--dx-out", type=float, default=0.002,
                    help="m of travel between CSV rows (scaled), in (0, --travel]")
    ap.add_argument("--dx-dump", type=float, default=0.05,
                    help="m between VTK dumps (scaled), in [0, the bin's length] (0: none)")
    ap.add_argument("--dx-checkpoint", type=float, default=0.05,
                    help="m between checkpoints (scaled), in [0, the bin's length] (0: none)")
    ap.add_argument("--compaction", type=float, default=COMPACTION_FACTOR,
                    help="the bound on the bins' compaction stress as a multiple of each soil state's "
                         "unconfined strength q_u, in [0, 50]: a bin is pressed to its fragment's compaction "
                         "stress or else to its state's dry density, never beyond the bound "
                         "(input/common/compaction.liggghts; 0: gravity-settled only; default %(default)g)")
    ap.add_argument("--bin-length", type=float, default=1.0,
                    help="the bins' length as a multiple of the paper's 650 mm (x --scale; width and depth "
                         "stay): the rear wall further ahead of the tool (docs/tillage.md, the bin's length); "
                         "in [1, 4], default %(default)g")
    ap.add_argument("--mass-scale", type=float, default=1.0,
                    help="density scaling of the pull, in [1, 100] (densities x F, gravity / F, time step "
                         "x sqrt F; docs/tillage.md, density scaling); a resumed case keeps its first segment's")
    ap.add_argument("--pull-var", action="append", default=[], metavar="NAME=VALUE",
                    help="a variable of input/tillage/pull.liggghts for every pull (repeatable), "
                         "e.g. stepsPerContact=10, skin=0.002, px=2")
    ap.add_argument("--soils", default=os.path.join(ROOT, "input", "soils", "calibrated"),
                    help="the folder of the soil fragments <soil>.liggghts (default: input/soils/calibrated, "
                         "the calibrated states and the stand-ins of those that could not be calibrated; "
                         "input/soils: the uncalibrated ones, for comparison)")
    ap.add_argument("--seed", type=int, default=0,
                    help="bins with another random radius assignment, >= 0 (0: the default bins)")
    ap.add_argument("--jobs", type=int, default=None, help="cases side by side, >= 1 (default: cores / np-per-case)")
    ap.add_argument("--np-per-case", type=int, default=1, help="MPI ranks per case, >= 1")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "tillage"))
    ap.add_argument("--exe", default=DEFAULT_EXE,
                    help="the liggghts-clay executable (default: this repository's build/)")
    ap.add_argument("--list", action="store_true", help="print the matrix and exit")
    ap.add_argument("--no-report", action="store_true")
    ap.add_argument("--pictures", action="store_true",
                    help="render each finished case with ParaView offscreen (pvpython, Xvfb) to "
                         "OUT/cases/<case>/paraview.png, which the report shows")
    ap.add_argument("--experiments", metavar="NAME[,NAME...]|all",
                    help="run the targeted experiments (clay_workflow/study/experiments.py, docs/tillage.md) into "
                         "OUT/experiments/ instead of the matrix: each experiment's cases at bin scale 0.5 in "
                         "the study's preparation and in its variant; the report of OUT shows them. With "
                         "--list: what they run")
    ap.add_argument("--publish", metavar="DEST",
                    help="write the report of the cases finished in OUT, then copy it with its plots, "
                         "summaries, forces CSVs, wall times and bin info (never restarts, VTK dumps or logs) "
                         "to DEST, e.g. docs/results/full-scale; runs nothing")
    ap.add_argument("--status", action="store_true",
                    help="print the progress of the cases in OUT (or, with --experiments, of the experiments' "
                         "runs): state, travel, wall time and an estimate of what is left; runs nothing")
    ap.add_argument("--restore", metavar="FROM",
                    help="take the cases finished in FROM (a study's published folder, e.g. docs/results/full-scale; "
                         "with --experiments, the experiments' cases in it) that OUT lacks back into OUT (an output "
                         "folder lost with its machine): they count as finished, with their published metrics; a bin "
                         "built again for a case still to pull is checked to be the one they were pulled through")
    ap.add_argument("--compare-with", metavar="FOLDER",
                    help="an earlier study's folder (its cases/*/summary.json, a published one too): the report "
                         "sets it beside this one, case by case and finding by finding")
    ap.add_argument("--bins-only", action="store_true", help="build the cases' soil bins and stop")
    ap.add_argument("--slurm", action="store_true",
                    help="write SLURM job arrays (bins, pulls, report) to OUT/slurm/ and submit them")
    ap.add_argument("--slurm-time", default="24:00:00",
                    help="time limit of each SLURM task ([DAYS-]HH[:MM[:SS]], SLURM's form)")
    ap.add_argument("--dry-run", action="store_true", help="with --slurm: write and print the scripts, submit nothing")
    return ap


def check(args):
    """Every option against its range and every input file, before anything runs (UserError)."""
    if not (0 < args.scale <= 1.0):
        refuse(TOOL, "--scale", args.scale, "the bin and tool scale must be in (0, 1]")
    if not (1 <= args.bin_length <= 4):
        refuse(TOOL, "--bin-length", args.bin_length, "the bin length over 650 mm x scale, -, must be in [1, 4]")
    length = bin_length_at_scale_1(args.bin_length)
    if not (0 < args.travel <= length):
        refuse(TOOL, "--travel", args.travel,
               f"the travel at scale 1, m, must be in (0, {length:g}], the bin's length at scale 1 "
               f"(x --bin-length {args.bin_length:g}); it is scaled with the bin")
    if not (0 < args.speed <= SPEED_MAX):
        refuse(TOOL, "--speed", args.speed, f"the tool speed, m/s, must be in (0, {SPEED_MAX:g}]")
    # the intervals are at scale 1, as the travel
    if not (0 < args.dx_out <= args.travel):
        refuse(TOOL, "--dx-out", args.dx_out,
               f"the travel between CSV rows at scale 1, m, must be in (0, {args.travel:g}], the --travel")
    for option, value in (("--dx-dump", args.dx_dump), ("--dx-checkpoint", args.dx_checkpoint)):
        if not (0 <= value <= length):
            refuse(TOOL, option, value, f"the travel between them at scale 1, m, must be in [0, {length:g}] (0: none)")
    if not (0 <= args.compaction <= 50):
        refuse(TOOL, "--compaction", args.compaction, "the multiple of q_u, -, must be in [0, 50]")
    if not (1 <= args.mass_scale <= 100):
        refuse(TOOL, "--mass-scale", args.mass_scale, "the density factor, -, must be in [1, 100]")
    for name_value in args.pull_var:
        if "=" not in name_value or not re.fullmatch(r"[A-Za-z_]\w*", name_value.split("=", 1)[0]) \
                or not name_value.split("=", 1)[1]:
            refuse(TOOL, "--pull-var", repr(name_value), "must be NAME=VALUE, NAME a variable of the pull deck")
    if args.seed < 0:
        refuse(TOOL, "--seed", args.seed, "the bin seed must be a whole number >= 0")
    if args.jobs is not None and args.jobs < 1:
        refuse(TOOL, "--jobs", args.jobs, "the cases side by side must be >= 1")
    if args.np_per_case < 1:
        refuse(TOOL, "--np-per-case", args.np_per_case, "the MPI ranks per case must be >= 1")
    check_slurm_time(TOOL, args.slurm_time)
    if args.dry_run and not args.slurm:
        refuse(TOOL, "--dry-run", "set", "it applies to --slurm only")
    if args.experiments and args.slurm:
        refuse(TOOL, "--experiments", args.experiments, "runs on this machine only (not with --slurm)")
    if args.compare_with is not None and not glob.glob(os.path.join(args.compare_with, "cases", "*", "summary.json")):
        refuse(TOOL, "--compare-with", args.compare_with, "must be a study's folder with cases/*/summary.json")
    if args.restore and not os.path.isdir(args.restore):
        refuse(TOOL, "--restore", args.restore, "must be a folder (a study's published results)")
    if not os.path.isdir(args.soils):
        refuse(TOOL, "--soils", args.soils, "must be the folder of the soil fragments <soil>.liggghts")
    if args.pictures and not shutil.which("pvpython"):
        refuse(TOOL, "--pictures", "set", "needs ParaView's pvpython on the PATH (scripts/install-deps.sh)")


def check_run_executable(args):
    """The executable a run needs (not --list, --status, --publish or --slurm --dry-run)."""
    if not args.dry_run:
        check_executable(TOOL, args.exe)
