"""Calibrates model clay to an experimental unconfined-compression curve.

Runs the virtual test (input/ucs/ucs.liggghts) for candidate parameter sets
and fits the simulated stress-strain curve to the measured one by least
squares over the whole curve. Every candidate prepares its own specimen with its
own parameters and then compresses it (the bonds form while the soil is pressed:
a specimen prepared with other parameters than it is tested with is not the soil
those parameters make, nor the bin that is pressed with them; docs/calibration.md).
Candidates run in parallel, one LIGGGHTS
process per free core, or as a SLURM job array (--slurm). Finished candidates
are never run again: each lives in RUN_DIR/runs/<hash of its parameters>/ and
an interrupted calibration resumes where it stopped when started again with
the same arguments. The best set is written as a deck fragment
(RUN_DIR/best.liggghts) and plotted against the experiment (RUN_DIR/fit.png);
RUN_DIR/calibrated.liggghts is the soil fragment with the fit and the compaction
stress at which the best candidate's specimen reached the state's density (use it in place of the
soil fragment everywhere: the bin is then pressed as the specimen was).

  postprocess/calibrate.py --experiment exp.csv \
      --param clayCohesionK3=0.0003:0.01:log --param clayElasticLimit=0.001:0.01 \
      --soil input/soils/hard-dry.liggghts --radius 0.0023 --run-dir out/calib

The experiment CSV has a header and two columns: axial strain (-) and axial
stress (kPa). Without a lab curve, --target-peak-kpa Q [--target-e50-mpa E]
fits the virtual test's peak stress (and secant modulus E50) instead:
misfit (peak/Q - 1)^2 + w (E50/E - 1)^2, w = --e50-weight. Free parameters are
soil-soil entries of the fragment's peratomtypepair properties (the tool pairs
keep their values); ':log' searches the range on a log scale. A run folder
remembers the inputs that change a result (soil file, the UCS and common decks,
radius, specimen size, strain end, rates, target) in inputs.json and refuses
other ones. See
docs/calibration.md.
"""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import subprocess
import sys

from .calibration_states import prepared_fragment
from ..io.deck_io import fix_prefix, property_line, read_fragment
from .ucs import read_curve, summarize

from ..io.cli import Parser, check_executable, check_slurm_time, refuse, run_main
from ..io.paths import DEFAULT_EXE, ROOT
from ..io.liggghts import ENV, error_line
from .lab_inputs import check_fragment

TOOL = "calibrate"


# ------------------------------------------------------------ parameters
class Param:
    """A free parameter NAME=LO:HI[:log] (--param of a calibration tool) and its unit scale."""

    def __init__(self, spec, tool=TOOL):
        name, _, rng = spec.partition("=")
        parts = rng.split(":")
        if not name or len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "log"):
            refuse(tool, "--param", repr(spec), "must be NAME=LO:HI or NAME=LO:HI:log")
        try:
            self.name, self.lo, self.hi = name, float(parts[0]), float(parts[1])
        except ValueError:
            refuse(tool, "--param", repr(spec), "LO and HI must be numbers")
        self.log = len(parts) == 3
        if not self.lo < self.hi or (self.log and self.lo <= 0):
            refuse(tool, "--param", repr(spec), "needs 0 < LO < HI on a log scale, LO < HI otherwise")

    def to_unit(self, v):
        if self.log:
            return (math.log(v) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        return (v - self.lo) / (self.hi - self.lo)

    def from_unit(self, u):
        u = min(max(u, 0.0), 1.0)
        if self.log:
            return math.exp(math.log(self.lo) + u * (math.log(self.hi) - math.log(self.lo)))
        return self.lo + u * (self.hi - self.lo)


def halton(i, base):
    f, r = 1.0, 0.0
    while i > 0:
        f /= base
        r += f * (i % base)
        i //= base
    return r


def candidate_key(values):
    text = json.dumps({k: float(f"{v:.6g}") for k, v in sorted(values.items())}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def rounded(values):
    return {k: float(f"{v:.6g}") for k, v in values.items()}


# ------------------------------------------------------------ experiment and objective
def read_experiment(path):
    """The lab curve of --experiment: a header, then rows of axial strain (-) and axial stress
    (kPa); a row that is not two numbers, a strain outside [0, 1] or fewer than 3 rows is a
    user error naming the file and the row."""
    strain, stress = [], []
    if not os.path.isfile(path):
        refuse(TOOL, "--experiment", path, "no such file")
    with open(path, encoding="utf-8") as f:
        rows = list(csv.reader(f))
    for n, row in enumerate(rows[1:], start=2):
        if not row or not row[0].strip():
            continue
        try:
            e, q = float(row[0]), float(row[1])
        except (ValueError, IndexError):
            refuse(TOOL, "--experiment", path, f"row {n} {row!r} is not axial strain (-), axial stress (kPa)")
        if not (0 <= e <= 1 and math.isfinite(q)):
            refuse(TOOL, "--experiment", path, f"row {n}: strain {e:g} must be in [0, 1] and the stress a number")
        strain.append(e)
        stress.append(q)
    if len(strain) < 3:
        refuse(TOOL, "--experiment", path, "needs a header and at least 3 rows of strain, stress_kPa")
    return strain, stress


def interpolate(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if x <= xs[k]:
            t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + t * (ys[k] - ys[k - 1])
    return None  # beyond the simulated range


def target_objective(target, sim, e50_weight):
    """Squared relative misfit of the peak stress (and of E50 when a target is given)."""
    xs, ys = sim
    if len(xs) < 5:
        return float("inf")
    s = summarize(xs, ys)
    peak_kpa, e50_mpa = target
    obj = (s["peak_stress_kPa"] / peak_kpa - 1) ** 2
    if e50_mpa:
        obj += e50_weight * (s["secant_modulus_MPa"] / e50_mpa - 1) ** 2
    return obj if math.isfinite(obj) else float("inf")


def objective(exp, sim):
    """Mean squared misfit over the experimental points, relative to the measured peak;
    exp = ('target', (peak kPa, E50 MPa or None), weight) for the target mode."""
    if exp[0] == "target":
        return target_objective(exp[1], sim, exp[2])
    es, ss = exp
    xs, ys = sim
    if len(xs) < 2:
        return float("inf")
    peak = max(abs(s) for s in ss) or 1.0
    total, n = 0.0, 0
    for e, s in zip(es, ss):
        v = interpolate(e, xs, ys)
        if v is None:
            v = 0.0  # the simulation stopped short: count it as a full miss
        total += ((v - s) / peak) ** 2
        n += 1
    return total / n


# ------------------------------------------------------------ running the virtual test
class Runner:
    def __init__(self, args, params):
        self.args, self.params = args, params
        self.run_dir = os.path.abspath(args.run_dir)
        self.exe = os.path.abspath(args.exe)
        self.soil = os.path.abspath(args.soil)
        _, self.props = read_fragment(self.soil)
        self.prefix = fix_prefix(self.soil)
        for p in params:
            if p.name not in self.props or not isinstance(self.props[p.name][0], list):
                raise SystemExit(f"calibrate: {p.name} is not a peratomtypepair property of {args.soil}")
        self.common = ["-var", "r", str(args.radius), "-var", "soil", self.soil,
                       "-var", "strainEnd", str(args.strain_end), "-var", "dstrain", str(args.dstrain),
                       "-var", "vplaten", str(args.vplaten)]
        if args.specimen_height:
            self.common += ["-var", "H", str(args.specimen_height)]
        if getattr(args, "diameter", None):
            self.common += ["-var", "D", str(args.diameter)]

    def liggghts(self, folder, variables):
        # (not '-screen none': some LIGGGHTS 3.8 fixes then write to a null screen and crash);
        # every deck runs from the repository root, its output goes to -var out
        cmd = [self.exe, "-in", "input/ucs/ucs.liggghts", "-echo", "none", "-log", "none"] + variables
        p = subprocess.run(cmd, cwd=ROOT, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, errors="replace")
        if p.returncode < 0:  # killed (a signal): not the candidate's fault, nothing to cache
            raise SystemExit(f"calibrate: LIGGGHTS in {folder} was killed (signal {-p.returncode}); "
                             "run the calibration again to resume")
        if p.returncode != 0:
            log = os.path.join(folder, "log.lammps")
            tail = open(log, errors="replace", encoding="utf-8").read()[-1500:] if os.path.exists(log) else p.stdout[-1500:]
            raise RuntimeError(f"LIGGGHTS failed in {folder}:\n{tail}")

    def params_fragment(self, values):
        text = "# candidate of postprocess/calibrate.py: soil-soil entries replaced\n"
        for name, v in values.items():
            m = [row[:] for row in self.props[name]]
            for i in (0, 1):
                for j in (0, 1):
                    m[i][j] = v
            text += property_line(name, m, self.prefix)
        return text

    def candidate_dir(self, values):
        return os.path.join(self.run_dir, "runs", candidate_key(values))

    def prepare_candidate(self, values):
        """The candidate's folder and the deck's variables: one LIGGGHTS run that prepares the
        specimen with the candidate's parameters (its packing.txt, specimen.restart) and
        compresses it (ucs_raw.csv)."""
        folder = self.candidate_dir(values)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "params.liggghts"), "w", encoding="utf-8") as f:
            f.write(self.params_fragment(values))
        with open(os.path.join(folder, "params.json"), "w", encoding="utf-8") as f:
            json.dump(values, f)
        return folder, self.common + ["-var", "prepare", "1", "-var", "compress", "1",
                                      "-var", "params", os.path.join(folder, "params.liggghts"),
                                      "-var", "out", folder]

    def evaluate(self, values, exp):
        folder, variables = self.prepare_candidate(values)
        result = os.path.join(folder, "result.json")
        if os.path.exists(result):  # finished in an earlier (interrupted) calibration
            return json.load(open(result, encoding="utf-8"))["objective"]
        try:
            self.liggghts(folder, variables)
        except RuntimeError as e:  # e.g. a parameter set the model rejects: no fit
            print(f"calibrate: candidate {values} failed, misfit = inf\n{str(e)[-400:]}", flush=True)
            with open(result, "w", encoding="utf-8") as f:
                json.dump({"params": values, "objective": float("inf"), "error": str(e)[-2000:]}, f)
            return float("inf")
        return self.finish(folder, values, exp)

    def finish(self, folder, values, exp):
        obj = objective(exp, read_curve(folder))
        with open(os.path.join(folder, "result.json"), "w", encoding="utf-8") as f:
            json.dump({"params": values, "objective": obj}, f)
        return obj


# ------------------------------------------------------------ SLURM
def slurm_script(runner, batch, jobs_file):
    lines = [
        "#!/bin/bash",
        "#SBATCH --job-name=clay-calibrate",
        f"#SBATCH --array=0-{len(batch) - 1}",
        "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=1",
        f"#SBATCH --time={runner.args.slurm_time}",
        f"#SBATCH --output={runner.run_dir}/runs/slurm-%A_%a.out",
        "# one candidate of postprocess/calibrate.py per array task; the candidates",
        f"# are the lines of {jobs_file}: <folder> <liggghts -var arguments>",
        "set -euo pipefail",
        f'line=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" {jobs_file})',
        'folder=${line%% *}; vars=${line#* }',
        f'cd {ROOT}  # every deck runs from the repository root; its output goes to -var out',
        f'[ -e "$folder/result.json" ] || srun {runner.exe} -in input/ucs/ucs.liggghts '
        '-echo none -log none $vars > /dev/null && touch "$folder/done"',
    ]
    return "\n".join(lines) + "\n"


def run_slurm(runner, batch, exp, dry_run):
    os.makedirs(os.path.join(runner.run_dir, "runs"), exist_ok=True)
    jobs_file = os.path.join(runner.run_dir, "runs", "slurm-jobs.txt")
    todo = []
    with open(jobs_file, "w", encoding="utf-8") as f:
        for values in batch:
            folder, variables = runner.prepare_candidate(values)
            f.write(folder + " " + " ".join(variables) + "\n")
            todo.append((folder, values))
    script = slurm_script(runner, batch, jobs_file)
    path = os.path.join(runner.run_dir, "runs", "slurm-array.sh")
    open(path, "w", encoding="utf-8").write(script)
    if dry_run:
        print(script, end="")
        return None
    subprocess.run(["sbatch", "--wait", path], check=True)
    return [json.load(open(os.path.join(fo, "result.json"), encoding="utf-8"))["objective"]
            if os.path.exists(os.path.join(fo, "result.json")) else runner.finish(fo, v, exp)
            for fo, v in todo]


# ------------------------------------------------------------ the search
def free_cores():
    n = os.cpu_count() or 1
    try:
        busy = int(round(os.getloadavg()[0]))
    except OSError:
        busy = 0
    return max(1, n - busy)


def propose(params, history, round_no, batch_size, box, start):
    """Batch of unit-cube points: the start and a Halton spread first, then a
    shrinking box around the best point so far with the best of a quadratic
    fit through the points inside it."""
    d = len(params)
    if round_no == 0:
        pts = [start]
        i = 1
        while len(pts) < batch_size:
            pts.append([halton(i, b) for b in (2, 3, 5, 7, 11)[:d]])
            i += 1
        return pts
    best = min(history, key=lambda h: h[1])[0]
    pts = []
    q = quadratic_minimum(history, best, box)
    if q is not None:
        pts.append(q)
    # a small design around the best: +/- along each axis, then Halton in the box
    for k in range(d):
        for s in (-0.5, 0.5):
            p = list(best)
            p[k] = p[k] + s * box
            pts.append(p)
    i = 1 + round_no * 17
    while len(pts) < batch_size:
        pts.append([best[k] + (halton(i, (2, 3, 5, 7, 11)[k]) - 0.5) * box for k in range(d)])
        i += 1
    pts = [[min(max(x, 0.0), 1.0) for x in p] for p in pts]
    return pts[:max(batch_size, 1)]


def quadratic_minimum(history, best, box):
    """Minimum of a separable quadratic least-squares fit through points near the best."""
    try:
        import numpy as np
    except ImportError:
        return None
    near = [(p, f) for p, f in history if math.isfinite(f) and max(abs(a - b) for a, b in zip(p, best)) <= 1.5 * box]
    d = len(best)
    if len(near) < 2 * d + 2:
        return None
    X = np.array([[1.0] + [p[k] - best[k] for k in range(d)] + [(p[k] - best[k]) ** 2 for k in range(d)]
                  for p, _ in near])
    y = np.array([f for _, f in near])
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    out = []
    for k in range(d):
        b, a = coef[1 + k], coef[1 + d + k]
        step = -b / (2 * a) if a > 0 else 0.0
        out.append(best[k] + max(-box, min(box, step)))
    return out


def main(argv=None):
    return run_main(TOOL, _main, argv)


def _main(argv):
    ap = Parser(prog=TOOL, description="Calibrate model clay to an unconfined compression curve.",
                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--experiment", help="CSV: axial strain (-), axial stress (kPa)")
    ap.add_argument("--target-peak-kpa", type=float, help="fit the peak stress to this (no lab curve)")
    ap.add_argument("--target-e50-mpa", type=float, help="and the secant modulus E50 to this")
    ap.add_argument("--e50-weight", type=float, default=1.0, help="weight of the E50 misfit")
    ap.add_argument("--strain-target", type=float, default=0.03,
                    help="target mode: axial strain the virtual test runs to (default 0.03)")
    ap.add_argument("--diameter", type=float, default=None, help="specimen diameter, m (default 0.05)")
    ap.add_argument("--param", action="append", required=True, help="NAME=LO:HI[:log], repeatable")
    ap.add_argument("--start", action="append", default=[], help="NAME=VALUE initial guess (default: middle)")
    ap.add_argument("--soil", default=os.path.join(ROOT, "input", "soils", "hard-dry.liggghts"))
    ap.add_argument("--radius", type=float, default=0.0023, help="particle radius, m")
    ap.add_argument("--strain-end", type=float, default=None,
                    help="axial strain the virtual test runs to (default: the experiment's last strain "
                         "x 1.25 + 0.002, since the curve starts where the platen first touches)")
    ap.add_argument("--dstrain", type=float, default=0.0005)
    ap.add_argument("--vplaten", type=float, default=1.0 / 60.0, help="m/s (1 m/min)")
    ap.add_argument("--specimen-height", type=float, default=None, help="m (default 0.1)")
    ap.add_argument("--run-dir", default="out/calibration")
    ap.add_argument("--exe", default=DEFAULT_EXE)
    ap.add_argument("--jobs", type=int, default=None, help="parallel runs (default: free cores)")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--batch", type=int, default=None, help="candidates per round (default: max(jobs, 2 d + 1))")
    ap.add_argument("--tolerance", type=float, default=0.01, help="stop when the search box is this small (unit cube)")
    ap.add_argument("--slurm", action="store_true", help="run each round as a SLURM job array")
    ap.add_argument("--slurm-time", default="04:00:00")
    ap.add_argument("--dry-run", action="store_true", help="with --slurm: print the first job script, run nothing")
    args = ap.parse_args(argv)

    params = [Param(s) for s in args.param]
    check_arguments(args, params)
    if args.experiment:
        exp = read_experiment(args.experiment)
        exp_name = args.experiment
    else:
        exp = ("target", (args.target_peak_kpa, args.target_e50_mpa), args.e50_weight)
        exp_name = f"peak {args.target_peak_kpa:g} kPa" + (
            f", E50 {args.target_e50_mpa:g} MPa (weight {args.e50_weight:g})" if args.target_e50_mpa else "")
        if args.strain_end is None:
            args.strain_end = args.strain_target
    if args.strain_end is None:
        # the deck counts strain from the platen's start above the specimen's
        # highest sphere; the curve is counted from the first touch, which the
        # rough top puts a little later, by an amount that varies with the
        # candidate (how the specimen relaxes). Without a margin a candidate's
        # curve can end before the experiment's, and the missing points count
        # as full misses (objective) whatever the parameters.
        args.strain_end = 1.25 * max(exp[0]) + 0.002
    starts = start_values(args.start, params)
    start = [p.to_unit(starts[p.name]) if p.name in starts else 0.5 for p in params]
    jobs = args.jobs or free_cores()
    batch = args.batch or max(jobs, 2 * len(params) + 1)
    runner = Runner(args, params)
    os.makedirs(runner.run_dir, exist_ok=True)
    check_inputs(runner.run_dir, args, exp)

    history, box, prev_best = [], 0.5, float("inf")
    for round_no in range(args.rounds):
        pts = propose(params, history, round_no, batch, box, start)
        values = [rounded({p.name: p.from_unit(u) for p, u in zip(params, pt)}) for pt in pts]
        print(f"calibrate: round {round_no + 1}/{args.rounds}, {len(values)} candidates, "
              f"{jobs if not args.slurm else 'SLURM'} in parallel", flush=True)
        if args.slurm:
            objs = run_slurm(runner, values, exp, args.dry_run)
            if objs is None:
                return 0
        else:
            with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
                objs = list(pool.map(lambda v: runner.evaluate(v, exp), values))
        for pt, v, o in zip(pts, values, objs):
            history.append(([p.to_unit(v[p.name]) for p in params], o))
            print("  " + " ".join(f"{k}={x:.4g}" for k, x in v.items()) + f"  misfit {o:.4g}", flush=True)
        best_f = min(f for _, f in history)
        if round_no > 0:  # shrink the box around the best, faster when a round found nothing better
            box *= 0.7 if best_f < prev_best - 1e-12 else 0.5
        prev_best = best_f
        if box < args.tolerance:
            break

    failed = failed_candidates(runner.run_dir)
    if failed:
        print(f"calibrate: {len(failed)} candidate(s) failed (misfit inf; their errors are in "
              "runs/*/result.json):", flush=True)
        for fc in failed:
            print("  " + " ".join(f"{k}={x:.4g}" for k, x in fc["params"].items()) + ": "
                  + error_line(fc["error"])[:300], flush=True)
    best_u, best_f = min(history, key=lambda h: h[1])
    if not math.isfinite(best_f):
        raise SystemExit(f"calibrate: every one of the {len(history)} candidates failed: no fit")
    best = rounded({p.name: p.from_unit(u) for p, u in zip(params, best_u)})
    with open(os.path.join(runner.run_dir, "best.liggghts"), "w", encoding="utf-8") as f:
        f.write(f"# best fit of postprocess/calibrate.py to {exp_name} (misfit {best_f:.4g})\n")
        f.write("# " + " ".join(sys.argv) + "\n")
        f.write(f"# include after {args.soil}\n")
        f.write(runner.params_fragment(best))
    with open(os.path.join(runner.run_dir, "best.json"), "w", encoding="utf-8") as f:
        json.dump({"params": best, "objective": best_f, "evaluations": len(history),
                   "failed": failed}, f, indent=1)
    plot_fit(runner, best, exp)
    calibrated = write_calibrated(runner.run_dir, args.soil, runner.candidate_dir(best))
    print("calibrate: best " + " ".join(f"{k}={v:.4g}" for k, v in best.items()) +
          f" misfit {best_f:.4g} after {len(history)} runs")
    print(f"calibrate: wrote {runner.run_dir}/best.liggghts, best.json, fit.png, {os.path.basename(calibrated)}")
    return 0


def check_arguments(args, params):
    """Every option against its range and every input file, before any run (UserError)."""
    if (args.experiment is None) == (args.target_peak_kpa is None):
        refuse(TOOL, "--experiment / --target-peak-kpa", f"{args.experiment} / {args.target_peak_kpa}",
               "give one: a lab curve, or a peak stress (and --target-e50-mpa)")
    positive = (("--target-peak-kpa", args.target_peak_kpa, "the peak stress, kPa"),
                ("--target-e50-mpa", args.target_e50_mpa, "the secant modulus E50, MPa"),
                ("--diameter", args.diameter, "the specimen diameter, m"),
                ("--specimen-height", args.specimen_height, "the specimen height, m"),
                ("--radius", args.radius, "the sphere radius, m"),
                ("--vplaten", args.vplaten, "the platen speed, m/s"),
                ("--dstrain", args.dstrain, "the strain between curve points, -"))
    for option, value, what in positive:
        if value is not None and not (value > 0 and math.isfinite(value)):
            refuse(TOOL, option, value, f"{what}, must be > 0")
    if args.target_e50_mpa is not None and args.target_peak_kpa is None:
        refuse(TOOL, "--target-e50-mpa", args.target_e50_mpa, "needs --target-peak-kpa")
    if not args.e50_weight >= 0:
        refuse(TOOL, "--e50-weight", args.e50_weight, "the weight of the E50 misfit must be >= 0")
    for option, value in (("--strain-target", args.strain_target), ("--strain-end", args.strain_end)):
        if value is not None and not (0 < value <= 0.5):
            refuse(TOOL, option, value, "the axial strain, -, must be in (0, 0.5]")
    if args.vplaten > 1.0:
        refuse(TOOL, "--vplaten", args.vplaten, "the platen speed, m/s, must be in (0, 1] (quasi-static)")
    d = args.diameter or 0.05
    if args.radius >= d / 4:
        refuse(TOOL, "--radius", args.radius, f"must be below a quarter of the specimen diameter {d:g} m")
    for option, value, low in (("--jobs", args.jobs, 1), ("--rounds", args.rounds, 1), ("--batch", args.batch, 1)):
        if value is not None and value < low:
            refuse(TOOL, option, value, f"must be >= {low}")
    if not (0 < args.tolerance < 1):
        refuse(TOOL, "--tolerance", args.tolerance, "the search box's size (unit cube) must be in (0, 1)")
    if args.dry_run and not args.slurm:
        refuse(TOOL, "--dry-run", "set", "it applies to --slurm only")
    check_slurm_time(TOOL, args.slurm_time)
    _, props = check_fragment(TOOL, "--soil", args.soil)
    names = [p.name for p in params]
    for p in params:
        if p.name not in props:
            refuse(TOOL, "--param", p.name, f"is no fix property/global of the --soil fragment {args.soil} "
                                            f"(it has {', '.join(sorted(n for n in props if n.startswith('clay')))})")
    if len(set(names)) != len(names):
        refuse(TOOL, "--param", ",".join(names), "names a parameter twice")
    start_values(args.start, params)
    if not args.dry_run:  # a dry run only prints the job script (for the cluster's executable)
        check_executable(TOOL, args.exe)


def start_values(specs, params, tool=TOOL):
    """{NAME: value} of --start NAME=VALUE, each a --param and inside its range."""
    by_name = {p.name: p for p in params}
    starts = {}
    for spec in specs:
        name, _, value = spec.partition("=")
        if name not in by_name:
            refuse(tool, "--start", repr(spec), f"NAME must be one of the --param names ({', '.join(by_name)})")
        try:
            v = float(value)
        except ValueError:
            refuse(tool, "--start", repr(spec), "must be NAME=VALUE, VALUE a number")
        p = by_name[name]
        if not (p.lo <= v <= p.hi):
            refuse(tool, "--start", repr(spec), f"VALUE must be inside the --param range [{p.lo:g}, {p.hi:g}]")
        starts[name] = v
    return starts


def write_calibrated(run_dir, soil, best_dir):
    """RUN_DIR/calibrated.liggghts: the soil fragment, the compaction stress at which the best
    candidate's specimen (best_dir), prepared with the fitted parameters, reached the state's
    density (the one preparation: every deck that includes the fragment presses its soil to
    it, the bin included) and the fitted values. The fragment to use in place of the soil's
    everywhere (tillage_runner.py --soils)."""
    words = open(os.path.join(best_dir, "packing.txt"), encoding="utf-8").read().split()
    if "compaction_stress_Pa" not in words:
        raise SystemExit(f"calibrate: {best_dir}/packing.txt does not say how the specimen was pressed: "
                         "prepared by decks older than the density criterion; use another --run-dir")
    stress = float(words[words.index("compaction_stress_Pa") + 1])
    path = os.path.join(run_dir, "calibrated.liggghts")
    prepared_fragment(soil, path, stress)
    fitted = "".join(line for line in open(os.path.join(run_dir, "best.liggghts"), encoding="utf-8") if not line.startswith("#"))
    with open(path, "a", encoding="utf-8") as f:
        f.write("\n# fitted values (best.liggghts)\n" + fitted)
    return path


def failed_candidates(run_dir):
    """The candidates of run_dir whose LIGGGHTS run failed: their parameters and error."""
    out = []
    runs = os.path.join(run_dir, "runs")
    for key in sorted(os.listdir(runs)) if os.path.isdir(runs) else []:
        path = os.path.join(runs, key, "result.json")
        if os.path.exists(path):
            r = json.load(open(path, encoding="utf-8"))
            if "error" in r:
                out.append({"params": r["params"], "error": r["error"]})
    return out


def check_inputs(run_dir, args, exp):
    """The runs of a folder are cached by parameter values only: every other
    input that changes a result is kept in inputs.json on the first use, and a
    later call with other inputs is refused (it would silently reuse runs)."""
    soil_hash = hashlib.sha256(open(args.soil, "rb").read()).hexdigest()[:16]
    decks = hashlib.sha256()  # the decks the runs used: a changed deck makes them stale
    for folder in ("ucs", "common"):
        for name in sorted(os.listdir(os.path.join(ROOT, "input", folder))):
            decks.update(name.encode() + open(os.path.join(ROOT, "input", folder, name), "rb").read())
    exp_key = list(exp[1]) + [exp[2]] if exp[0] == "target" else \
        hashlib.sha256(json.dumps(exp).encode()).hexdigest()[:16]
    inputs = {"soil_sha256": soil_hash, "decks_sha256": decks.hexdigest()[:16], "radius_m": args.radius, "diameter_m": args.diameter,
              "specimen_height_m": args.specimen_height, "strain_end": args.strain_end,
              "dstrain": args.dstrain, "vplaten_m_s": args.vplaten, "objective": exp_key,
              "exe": os.path.abspath(args.exe),
              # every candidate prepares its own specimen (earlier folders shared one, prepared
              # with the soil fragment's parameters: their runs are not comparable)
              "preparation": "per candidate"}
    keep_inputs(run_dir, inputs, TOOL)


def keep_inputs(run_dir, inputs, tool):
    """RUN_DIR/inputs.json: written on a folder's first use; a later call whose inputs differ
    from it is refused, naming what changed (its cached runs would be silently reused)."""
    inputs = json.loads(json.dumps(inputs))  # as it reads back (lists, floats)
    path = os.path.join(run_dir, "inputs.json")
    if os.path.exists(path):
        old = json.load(open(path, encoding="utf-8"))
        diff = {k: (old.get(k), v) for k, v in inputs.items() if old.get(k) != v}
        if diff:
            raise SystemExit(f"{tool}: {run_dir} holds runs made with other inputs "
                             f"(was, now: {diff}); use another --run-dir")
    else:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(inputs, f, indent=1)


def plot_fit(runner, best, exp):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    strain, stress = read_curve(runner.candidate_dir(best))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    if exp[0] == "target":
        peak, e50 = exp[1]
        ax.axhline(peak, color="k", ls="--", lw=1, label=f"target peak {peak:g} kPa")
        if e50:
            ax.plot([0, 100 * peak / 2 / (e50 * 1e3)], [0, peak / 2], "k:", label=f"target E50 {e50:g} MPa")
    else:
        ax.plot([e * 100 for e in exp[0]], exp[1], "o", ms=4, mfc="none", color="k", label="experiment")
    ax.plot([e * 100 for e in strain], stress, "-", color="tab:red",
            label="best fit: " + ", ".join(f"{k} = {v:.3g}" for k, v in best.items()))
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (kPa)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(runner.run_dir, "fit.png"), dpi=110)
