"""Calibrates model clay on two lab tests at once: the unconfined compression (its peak, and E50
as a weighted term) and the triaxial test (c and phi from the envelope of the confined tests'
Mohr circles, sigma3 > 0, as Table 2's from 50, 70 and 100 kPa), both read off one triaxial
series per candidate (sigma3 = 0 is the unconfined test, in the same cell).

Every candidate prepares its own specimen with its own parameters (the bonds form while the
soil is pressed) and is tested at every sigma3 by the triaxial test of postprocess/triaxial.py
(input/triaxial/); the free parameters are searched by scipy's COBYLA (a derivative-free
trust-region method for a few expensive evaluations) on the unit cube of their ranges. The
misfit counts each target in units of its tolerance (docs/calibration.md):

  ((peak/q_u - 1)/0.10)^2 + ((c/c_T - 1)/0.20)^2 + w_phi ((phi - phi_T)/4 deg)^2
    + w_E ((E50/E - 1)/1.0)^2

q_u = 2 c_T tan(45 + phi_T/2), c_T, phi_T and E of the soil fragment (Table 2). Finished
candidates are never run again (RUN_DIR/runs/<hash>/ keeps their tests' numbers, scored with
the call's weights): the search is deterministic, so an interrupted calibration replays the
finished ones from their results and goes on. --packings N tests every candidate on N packings
(side by side, --jobs shared among them) and scores the means of their numbers (a small
specimen's c and phi scatter between packings by more than the tolerances). The best
candidate is then tested again on --repeats other packings (triaxial --seed) and the mean and
scatter of its numbers reported; RUN_DIR/calibrated.liggghts is the soil fragment with the
compaction stress at which the best candidate's specimen reached the state's density, the
fixed options and the fitted values: the fragment to use everywhere (the shear box checks it,
the bin is pressed like the specimen).

  postprocess/calibrate_joint.py --soil input/soils/hard-dry.liggghts \\
      --options input/soils/options/friction-on-net.liggghts \\
      --param clayBondShearRatio=0.5:1.2 --param clayCohesionK3=0.0003:0.001:log \\
      --radius 0.00425 --mass-scale 9 --run-dir out/joint/hard-dry

Free parameters are peratomtypepair properties: the soil-soil entries of a property the soil
or options fragment sets are replaced (the tool pairs keep their values); a property neither
sets (an option such as clayBondShearRatio) is set for every pair. --slurm writes the
calibration as one SLURM job of --jobs cores (RUN_DIR/slurm-calibration.sh) and submits it.
"""
import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import re
import shlex
import subprocess
import sys

from ..io.cli import Parser, UserError, check_slurm_time, refuse, run_main
from ..io.deck_io import property_line, read_fragment
from ..io.liggghts import RunFailed
from ..io.paths import DEFAULT_EXE, ROOT
from . import triaxial_cell
from .calibration import Param, candidate_key, keep_inputs, rounded, start_values, write_calibrated
from .lab_inputs import check_fragment
from .triaxial import mean_sd, mohr_coulomb_ucs

TOOL = "calibrate_joint"
# the tolerances the misfit counts in (docs/calibration.md, the targets)
PEAK_TOLERANCE, C_TOLERANCE, PHI_TOLERANCE_DEG, E50_TOLERANCE = 0.10, 0.20, 4.0, 1.0
# the circles c and phi are fitted on (numbers()): a cached result of another analysis is read again
ENVELOPE = "confined, its Mohr-Coulomb strength over the unconfined peak"
# the misfit of a candidate the law rejects or whose tests give no envelope: finite, so that
# COBYLA steps back from it instead of stopping
FAILED_MISFIT = 1.0e4


def targets(soil):
    """Table 2's numbers for the soil fragment: c (kPa), phi (deg), q_u (kPa), E (MPa)."""
    v, _ = read_fragment(soil)
    c, phi = v["clayCohesionUpperKPa"], v["clayFrictionAngleUpperDeg"]
    return {"c_kPa": c, "phi_deg": phi, "q_u_kPa": mohr_coulomb_ucs(c, phi), "E_MPa": v["clayYoungsUpper"] / 1e6}


def misfit_terms(n, target, phi_weight, e50_weight):
    """{term: value} of the misfit (the module's formula) for a candidate's numbers (numbers())."""
    return {"peak": ((n["ucs_peak_kPa"] / target["q_u_kPa"] - 1) / PEAK_TOLERANCE) ** 2,
            "c": ((n["c_kPa"] / target["c_kPa"] - 1) / C_TOLERANCE) ** 2,
            "phi": phi_weight * ((n["phi_deg"] - target["phi_deg"]) / PHI_TOLERANCE_DEG) ** 2,
            "e50": e50_weight * ((n["e50_MPa"] / target["E_MPa"] - 1) / E50_TOLERANCE) ** 2}


def numbers(summary):
    """The candidate's numbers a reader compares with Table 2, from its triaxial summary."""
    f = summary["fit_confined"]  # the paper's c and phi: the confined circles (check: two at least)
    e50 = next(r["e50_kPa"] for r in summary["runs"] if r["sigma3_target_kPa"] == 0) / 1000
    return {"ucs_peak_kPa": summary["ucs_peak_kPa"], "c_kPa": f["c_kPa"], "c_se_kPa": f["c_se_kPa"],
            "phi_deg": f["phi_deg"], "phi_se_deg": f["phi_se_deg"], "e50_MPa": e50,
            # the check that the two tests describe one material: the confined envelope's
            # unconfined strength 2c tan(45 + phi/2) over the unconfined test's peak
            "mohr_coulomb_over_ucs": mohr_coulomb_ucs(f["c_kPa"], f["phi_deg"]) / summary["ucs_peak_kPa"],
            "peaked": sum(bool(r["failed"]) for r in summary["runs"]), "tests": len(summary["runs"])}


class Candidates:
    """Writes, runs and remembers the candidates of one run folder."""

    def __init__(self, args, params):
        self.args, self.params = args, params
        self.run_dir = os.path.abspath(args.run_dir)
        self.fragments = [args.soil] + ([args.options] if args.options else [])
        self.active = triaxial_cell.active_fixes(self.fragments)
        _, self.soil_props = read_fragment(args.soil)
        self.ntypes = len(next(m for m in self.soil_props.values() if isinstance(m, list)))
        self.target = targets(args.soil)
        self.history = []

    def fragment_text(self, values):
        """The params fragment of a candidate: the options fragment, then each free value."""
        text = "# candidate of postprocess/calibrate_joint.py\n"
        if self.args.options:
            text += f"# the fixed options: {self.args.options}\n" + open(self.args.options, encoding="utf-8").read().rstrip("\n") + "\n"
        for name, v in values.items():
            if name in self.active:  # replace the soil-soil entries of the fix in effect
                fix_id, matrix = self.active[name]
                m = [row[:] for row in matrix]
                for i in (0, 1):
                    for j in (0, 1):
                        m[i][j] = v
                prefix = fix_id[:-len(name)]
                text += property_line(name, m, prefix, new_id="joint")
            else:
                # an option neither fragment sets: the soil pairs take the value; the tool's pairs
                # keep the law's default where the default is a value of the parameter's range
                # (a bond tensile strength of the soil is not the steel's), else they take the
                # value too (an option whose default is 'off' cannot be off for one pair only)
                tool = LAW_DEFAULTS.get(name, v)
                m = [[v if i < 2 and j < 2 else tool for j in range(self.ntypes)] for i in range(self.ntypes)]
                rows = " &\n   ".join(" ".join(f"{x:.8g}" for x in row) for row in m)
                text += f"fix joint_{name} all property/global {name} peratomtypepair {self.ntypes} &\n   {rows}\n"
        return text

    def folder(self, values, seed=0):
        key = candidate_key(values)
        return os.path.join(self.run_dir, "runs", key if seed == 0 else f"{key}-seed{seed}")

    def triaxial_args(self, values, folder, seed, jobs=None):
        a = self.args
        argv = ["--soil", a.soil, "--params", os.path.join(folder, "params.liggghts"), "--radius", str(a.radius),
                "--sigma3"] + [f"{s:g}" for s in a.sigma3] + [
                "--mass-scale", str(a.mass_scale), "--strain-end", str(a.strain_end), "--seed", str(seed),
                "--out", folder, "--jobs", str(jobs or a.jobs), "--exe", a.exe,
                "--drainage", a.drainage, "--volume-loop-gain", str(a.volume_loop_gain),
                "--peak-window", str(a.peak_window)]
        if a.compaction_stress:
            argv += ["--compaction-stress", str(a.compaction_stress)]
        argv += ["--density-in", a.density_in]
        return triaxial_cell.parse(argv)

    def envelope(self):
        """The analysis a cached candidate's numbers come from (another one: read again)."""
        w = getattr(self.args, "peak_window", 0)
        return ENVELOPE + (f"; the peaks over {w:g} of axial strain" if w else "")

    def write_params(self, values, folder):
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "params.liggghts"), "w", encoding="utf-8") as f:
            f.write(self.fragment_text(values))

    def run_side_by_side(self, values, seeds):
        """Runs the tests of the packings `seeds` of a candidate at once, --jobs shared among
        them (each packing's preparation is one serial run: side by side they keep every core
        busy), without analysing them; evaluate() then reads the finished tests. A run the law
        or the deck refuses is recorded as failed here (evaluate() does not run it again); one
        killed or out of time is left to evaluate(), which resumes it."""
        todo = [s for s in seeds if not os.path.exists(os.path.join(self.folder(values, s), "result.json"))]
        if len(todo) < 2 or self.args.jobs < 2:
            return
        # at most --jobs packings at once, the jobs shared among them; the packings of a last
        # round that is not full share them among fewer (5 packings on 2 jobs: four with one
        # job each, two at a time, then the fifth with both; it starts when a thread is free,
        # so it may share the cores with the fourth's last tests for a while)
        workers = min(len(todo), self.args.jobs)
        last = len(todo) % workers
        jobs = {s: max(1, self.args.jobs // (last if last and k >= len(todo) - last else workers))
                for k, s in enumerate(todo)}
        print(f"{TOOL}: candidate " + " ".join(f"{k}={x:.4g}" for k, x in values.items())
              + f", packings {', '.join(map(str, todo))} side by side in {self.folder(values)}*", flush=True)

        def one(seed):
            folder = self.folder(values, seed)
            self.write_params(values, folder)
            try:
                triaxial_cell.run(self.triaxial_args(values, folder, seed, jobs[seed]), analysed=False)
            except RunFailed as e:
                if "ERROR" in str(e):
                    self.record_failure(values, seed, e)

        with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(one, todo))

    def evaluate(self, values, seed=0):
        """The candidate's result {params, seed, numbers, terms, misfit} (cached in its folder)."""
        folder = self.folder(values, seed)
        result_path = os.path.join(folder, "result.json")
        if os.path.exists(result_path):  # the test's numbers; the misfit with today's weights
            cached = json.load(open(result_path, encoding="utf-8"))
            if "numbers" in cached and cached.get("envelope") != self.envelope():
                # numbers of an older analysis (the envelope through every circle): the finished
                # tests are read again, none is run, and the numbers are today's
                cached["numbers"] = numbers(triaxial_cell.run(self.triaxial_args(values, folder, seed)))
                cached["envelope"] = self.envelope()
                with open(result_path, "w", encoding="utf-8") as f:
                    json.dump(cached, f, indent=1)
            return self.scored(cached)
        self.write_params(values, folder)
        result = {"params": values, "seed": seed, "envelope": self.envelope()}
        targs = self.triaxial_args(values, folder, seed)
        done = triaxial_cell.tests_finished(folder, targs.sigma3)
        print(f"{TOOL}: {'reading the tests of ' if done else ''}candidate "
              + " ".join(f"{k}={x:.4g}" for k, x in values.items())
              + (f" (packing {seed})" if seed else "") + f" in {folder}", flush=True)
        try:
            result["numbers"] = numbers(triaxial_cell.run(targs))
        except RunFailed as e:
            if "ERROR" not in str(e):  # killed, out of time: not the parameters' doing, nothing cached
                raise SystemExit(f"{TOOL}: {e}; run the calibration again to resume") from None
            return self.scored(self.record_failure(values, seed, e))  # the law or the deck refuses the set
        except ValueError as e:  # the circles give no envelope
            return self.scored(self.record_failure(values, seed, e))
        with open(result_path, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=1)
        return self.scored(result)

    def record_failure(self, values, seed, error):
        """Caches the packing `seed` of a candidate as failed with `error` (its last 2000
        characters) and returns that result."""
        result = {"params": values, "seed": seed, "envelope": self.envelope(), "error": str(error)[-2000:]}
        with open(os.path.join(self.folder(values, seed), "result.json"), "w", encoding="utf-8") as f:
            json.dump(result, f, indent=1)
        return result

    def scored(self, result):
        """The result with its misfit terms and misfit under this calibration's weights."""
        if "numbers" in result:
            terms = misfit_terms(result["numbers"], self.target, self.args.phi_weight, self.args.e50_weight)
            return dict(result, terms=terms, misfit=sum(terms.values()))
        return dict(result, terms=None, misfit=FAILED_MISFIT)

    def evaluate_packings(self, values):
        """The candidate on --packings packings (seeds 0, 1, ...): one result whose numbers are
        the packings' means (the packing noise of c and phi falls as 1/sqrt(n)), failed if any
        packing failed; "packings" holds each packing's result."""
        self.run_side_by_side(values, range(self.args.packings))
        runs = [self.evaluate(values, seed) for seed in range(self.args.packings)]
        if len(runs) == 1:
            return runs[0]
        failed = [r for r in runs if "numbers" not in r]
        if failed:
            return dict(failed[0], packings=runs)
        return self.scored({"params": values, "numbers": mean_numbers([r["numbers"] for r in runs]),
                            "packings": runs})

    def misfit(self, unit_point):
        values = rounded({p.name: p.from_unit(u) for p, u in zip(self.params, unit_point)})
        r = self.evaluate_packings(values)
        self.history.append(r)
        n = r.get("numbers")
        print(f"  {len(self.history):2d}: " + " ".join(f"{k}={x:.4g}" for k, x in values.items())
              + (f"  peak {n['ucs_peak_kPa']:.0f} kPa, c {n['c_kPa']:.0f} kPa, phi {n['phi_deg']:.1f} deg,"
                 f" E50 {n['e50_MPa']:.1f} MPa" if n else "  failed: " + r["error"][-200:])
              + f"  misfit {r['misfit']:.4g}", flush=True)
        return r["misfit"]


def mean_numbers(ns):
    """The mean of several packings' numbers(): means of the values, the standard errors of the
    means (sqrt of the summed squares over n), the counts summed."""
    n = len(ns)
    out = {}
    for key in ns[0]:
        xs = [x[key] for x in ns]
        if key in ("peaked", "tests"):
            out[key] = sum(xs)
        elif key.endswith("_se_kPa") or key.endswith("_se_deg"):
            out[key] = math.sqrt(sum(x * x for x in xs)) / n
        else:
            out[key] = sum(xs) / n
    return out


def search(cands, start, budget, step):
    """COBYLA on the unit cube from start: at most `budget` candidates, first steps `step`."""
    from scipy.optimize import minimize
    d = len(start)
    cons = [{"type": "ineq", "fun": (lambda u, k=k: u[k])} for k in range(d)] + \
           [{"type": "ineq", "fun": (lambda u, k=k: 1.0 - u[k])} for k in range(d)]
    minimize(cands.misfit, start, method="COBYLA", constraints=cons,
             options={"rhobeg": step, "maxiter": budget, "catol": 0.0, "tol": 0.02})
    return min(cands.history, key=lambda r: r["misfit"])


def repeats(cands, best, n):
    """The best candidate on n more packings than the search's: every packing's result, the mean
    and the sample standard deviation of its numbers."""
    cands.run_side_by_side(best["params"], range(cands.args.packings + n))
    runs = [cands.evaluate(best["params"], seed) for seed in range(cands.args.packings + n)]
    ok = [r for r in runs if "numbers" in r]
    stats = {}
    for key in ("ucs_peak_kPa", "c_kPa", "phi_deg", "e50_MPa", "mohr_coulomb_over_ucs"):
        xs = [r["numbers"][key] for r in ok]
        mean, sd = mean_sd(xs)
        stats[key] = {"mean": mean, "sd": sd, "values": xs}
    return runs, stats


def slurm(args, argv):
    """RUN_DIR/slurm-calibration.sh: this calibration as one SLURM job of --jobs cores."""
    cmd = [sys.executable, os.path.join(ROOT, "postprocess", "calibrate_joint.py")] + \
          [a for a in argv if a not in ("--slurm", "--dry-run")]
    lines = ["#!/bin/bash", "#SBATCH --job-name=clay-calibrate-joint", "#SBATCH --ntasks=1",
             f"#SBATCH --cpus-per-task={args.jobs}", f"#SBATCH --time={args.slurm_time}",
             f"#SBATCH --output={os.path.abspath(args.run_dir)}/slurm-%j.out",
             "# postprocess/calibrate_joint.py in one allocation: its candidates' tests run side by",
             "# side on the job's cores; resubmitted, it resumes from the finished candidates",
             "set -euo pipefail", f"cd {ROOT}", " ".join(shlex.quote(c) for c in cmd)]
    path = os.path.join(os.path.abspath(args.run_dir), "slurm-calibration.sh")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "w", encoding="utf-8").write("\n".join(lines) + "\n")
    if args.dry_run:
        print(open(path, encoding="utf-8").read(), end="")
    else:
        subprocess.run(["sbatch", path], check=True)
    return 0


def parse(argv):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0],
                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--soil", required=True, help="soil fragment (input/soils/...): its Table 2 c, phi, E are the targets")
    ap.add_argument("--options", help="fragment of fixed law options included before the candidate's values "
                                      "(input/soils/options/...)")
    ap.add_argument("--param", action="append", required=True, help="NAME=LO:HI[:log], repeatable")
    ap.add_argument("--start", action="append", default=[], help="NAME=VALUE initial guess (default: middle)")
    # the specimen's and the tests' own arguments, as postprocess/triaxial.py takes them (--sigma3
    # must include 0 here, the unconfined test is the calibration's first target, and two
    # confining stresses for c and phi)
    triaxial_cell.add_specimen_arguments(ap)
    ap.add_argument("--phi-weight", type=float, default=1.0, help="weight of the friction angle's term, - (>= 0)")
    ap.add_argument("--e50-weight", type=float, default=0.1, help="weight of the E50 term, - (>= 0)")
    ap.add_argument("--budget", type=int, default=12, help="candidates the search may run (>= number of params + 2)")
    ap.add_argument("--step", type=float, default=0.25, help="the search's first step, unit cube (0, 0.5]")
    ap.add_argument("--packings", type=int, default=1,
                    help="packings every candidate is tested on, its numbers their means (1 to 5)")
    ap.add_argument("--repeats", type=int, default=2, help="other packings the best is tested on (0 to 10)")
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--jobs", type=int, default=max(1, os.cpu_count() or 1), help="tests side by side")
    ap.add_argument("--exe", default=DEFAULT_EXE)
    ap.add_argument("--slurm", action="store_true", help="submit the calibration as one SLURM job")
    ap.add_argument("--slurm-time", default="24:00:00")
    ap.add_argument("--dry-run", action="store_true", help="with --slurm: print the job script, submit nothing")
    ap.add_argument("--check", action="store_true",
                    help="check every argument and input file, run and make nothing (for scripts that check first)")
    args = ap.parse_args(argv)
    params = [Param(s, TOOL) for s in args.param]
    check(args, params)
    return args, params


def clay_pair_specs():
    """{name: (default, lo, hi, lo_open, hi_open)} of model clay's peratomtypepair parameters
    named clay..., from the law's own table (src/law/clay_parameters.h, which
    docs/reference/model_clay.md mirrors)."""
    text = open(os.path.join(ROOT, "src", "law", "clay_parameters.h"), encoding="utf-8").read()
    return {name: (float(fallback), float(lo), math.inf if hi == "HUGE_VAL" else float(hi),
                   lo_open == "true", hi_open == "true")
            for name, fallback, lo, hi, lo_open, hi_open in re.findall(
                r'\{"(clay\w+)",\s*"[^"]*",\s*"[^"]*",\s*Layout::PerTypePair,\s*\w+,\s*([-\d.eE]+),'
                r'\s*([-\d.eE]+),\s*([-\d.eE]+|HUGE_VAL),\s*(true|false),\s*(true|false)', text)}


def clay_pair_parameters():
    """The names of model clay's peratomtypepair parameters (clay_pair_specs)."""
    return set(clay_pair_specs())


# the parameters whose default (the value the law takes when a deck leaves the parameter out) is
# a value of its own range: an option off by default outside its range ('off', r_s) is not here
LAW_DEFAULTS = {name: f for name, (f, a, b, lo_open, hi_open) in clay_pair_specs().items()
                if (f > a if lo_open else f >= a) and (f < b if hi_open else f <= b)}


def check(a, params):
    """Every argument and input file before anything runs (UserError)."""
    _, props = check_fragment(TOOL, "--soil", a.soil)
    if a.options:
        check_fragment(TOOL, "--options", a.options, soil=False)
    names = [p.name for p in params]
    if len(set(names)) != len(names):
        refuse(TOOL, "--param", ",".join(names), "names a parameter twice")
    pair_names = clay_pair_parameters()
    for p in params:
        if p.name not in pair_names and not isinstance(props.get(p.name), list):
            refuse(TOOL, "--param", p.name, "must be a peratomtypepair parameter of model clay "
                                            f"({', '.join(sorted(pair_names))}) or of the --soil fragment")
    start_values(a.start, params, TOOL)
    if 0 not in a.sigma3 or len({s for s in a.sigma3 if s > 0}) < 2:
        refuse(TOOL, "--sigma3", " ".join(f"{s:g}" for s in a.sigma3),
               "must include 0 (the unconfined test) and two confining stresses > 0 at least (c and phi "
               "are the confined circles' envelope)")
    for option, value, ok, what in (
            ("--phi-weight", a.phi_weight, a.phi_weight >= 0, ">= 0"),
            ("--e50-weight", a.e50_weight, a.e50_weight >= 0, ">= 0"),
            ("--budget", a.budget, a.budget >= len(params) + 2, f">= the number of --param + 2 = {len(params) + 2}"),
            ("--step", a.step, 0 < a.step <= 0.5, "in (0, 0.5] of the unit cube"),
            ("--repeats", a.repeats, 0 <= a.repeats <= 10, "in [0, 10]"),
            ("--packings", a.packings, 1 <= a.packings <= 16, "in [1, 16]"),
            ("--jobs", a.jobs, a.jobs >= 1, ">= 1")):
        if not ok:
            refuse(TOOL, option, value, f"must be {what}")
    if a.dry_run and not a.slurm:
        refuse(TOOL, "--dry-run", "set", "it applies to --slurm only")
    check_slurm_time(TOOL, a.slurm_time)
    # the triaxial test's own checks (radius, sigma3, strain, mass scale, executable), in this
    # tool's name
    try:
        triaxial_cell.parse(["--soil", a.soil, "--radius", str(a.radius), "--sigma3"]
                            + [f"{s:g}" for s in a.sigma3]
                            + ["--mass-scale", str(a.mass_scale), "--strain-end", str(a.strain_end),
                               "--compaction-stress", str(a.compaction_stress), "--density-in", a.density_in,
                               "--out", a.run_dir,
                               "--drainage", a.drainage, "--volume-loop-gain", str(a.volume_loop_gain),
                               "--peak-window", str(a.peak_window)]
                            + ([] if a.dry_run else ["--exe", a.exe]))
    except UserError as e:
        raise UserError(TOOL + str(e)[len(triaxial_cell.TOOL):]) from None


def check_inputs(run_dir, inputs, files, deck_folders):
    """The candidates of a folder are cached by their parameter values only (their results keep
    the tests' numbers; the misfit is scored from them with each call's weights): every other
    input that changes a result (the options, the fragments' and the decks' contents) is kept in
    RUN_DIR/inputs.json on the first use, and a later call with other inputs is refused (it
    would silently reuse runs)."""
    h = hashlib.sha256()
    for path in files:
        h.update(open(path, "rb").read())
    for folder in deck_folders:
        for name in sorted(os.listdir(os.path.join(ROOT, "input", folder))):
            h.update(name.encode() + open(os.path.join(ROOT, "input", folder, name), "rb").read())
    keep_inputs(run_dir, dict(inputs, inputs_sha256=h.hexdigest()[:16]), TOOL)


def plot_search(cands, best, path):
    """RUN_DIR/search.png: the candidates in the plane of the first two parameters (each labelled
    with its unconfined peak and c), and each candidate's peak / q_u, c / c_T and phi against
    the search's order, beside the targets."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, hist = cands.target, cands.history
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    names = [p.name for p in cands.params]
    ok = [r for r in hist if "numbers" in r]
    xs = [r["params"][names[0]] for r in ok]
    ys = [r["params"][names[1]] if len(names) > 1 else 0 for r in ok]
    sc = a1.scatter(xs, ys, c=[math.log10(max(r["misfit"], 1e-3)) for r in ok], cmap="viridis_r", s=60)
    fig.colorbar(sc, ax=a1, label="log10 misfit")
    for r, x, y in zip(ok, xs, ys):
        n = r["numbers"]
        a1.annotate(f"{n['ucs_peak_kPa']:.0f} / {n['c_kPa']:.0f} kPa", (x, y), fontsize=7,
                    xytext=(4, 4), textcoords="offset points")
    a1.plot([best["params"][names[0]]], [best["params"][names[1]] if len(names) > 1 else 0], "r+", ms=16)
    a1.set_xlabel(names[0])
    a1.set_ylabel(names[1] if len(names) > 1 else "")
    a1.set_title(f"candidates: unconfined peak / c (q_u {t['q_u_kPa']:.0f}, c {t['c_kPa']:g} kPa)")
    k = list(range(1, len(hist) + 1))
    num = [r.get("numbers") for r in hist]
    a2.plot(k, [n["ucs_peak_kPa"] / t["q_u_kPa"] if n else float("nan") for n in num], "o-", label="peak / q_u")
    a2.plot(k, [n["c_kPa"] / t["c_kPa"] if n else float("nan") for n in num], "s-", label="c / c (Table 2)")
    a2.axhspan(0.9, 1.1, color="tab:blue", alpha=0.12, label="peak within 10 %")
    a2.axhline(1, color="k", lw=0.8)
    a2.set_xlabel("candidate")
    a2.set_ylabel("ratio to the target")
    a3 = a2.twinx()
    a3.plot(k, [n["phi_deg"] if n else float("nan") for n in num], "^--", color="tab:green", label="φ, °")
    a3.axhline(t["phi_deg"], color="tab:green", lw=0.8, ls=":")
    a3.set_ylabel("φ, ° (dotted: Table 2)")
    a2.legend(fontsize=8, loc="upper left")
    a3.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_outputs(cands, best, stats):
    run_dir = cands.run_dir
    with open(os.path.join(run_dir, "best.liggghts"), "w", encoding="utf-8") as f:
        f.write(f"# best of postprocess/calibrate_joint.py (misfit {best['misfit']:.4g}): "
                + json.dumps(best["params"]) + "\n# " + " ".join(sys.argv) + "\n")
        f.write(cands.fragment_text(best["params"]))
    summary = {"params": best["params"], "misfit": best["misfit"], "terms": best["terms"],
               "numbers": best["numbers"], "repeats": stats, "targets": cands.target,
               "options": cands.args.options, "evaluations": len(cands.history),
               "folder": os.path.relpath(cands.folder(best["params"]), run_dir),
               "history": [{"params": r["params"], "misfit": r["misfit"], "numbers": r.get("numbers"),
                            "error": r.get("error")} for r in cands.history]}
    with open(os.path.join(run_dir, "best.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1)
    plot_search(cands, best, os.path.join(run_dir, "search.png"))
    return write_calibrated(run_dir, cands.args.soil, os.path.join(cands.folder(best["params"]), "specimen"))


def main(argv=None):
    def body(argv):
        args, params = parse(argv)
        if args.check:
            return 0
        if args.slurm:
            return slurm(args, argv)
        cands = Candidates(args, params)
        os.makedirs(cands.run_dir, exist_ok=True)
        check_inputs(cands.run_dir, {
            "soil": os.path.abspath(args.soil), "options": args.options and os.path.abspath(args.options), "radius_m": args.radius, "sigma3_Pa": args.sigma3,
            "mass_scale": args.mass_scale, "strain_end": args.strain_end,
            "compaction_stress_Pa": args.compaction_stress, "exe": os.path.abspath(args.exe),
            **({"drainage": args.drainage, "volume_loop_gain": args.volume_loop_gain}
               if args.drainage != "drained" else {}),
            **({"density_in": args.density_in} if args.density_in != "mould" else {})},
            files=[args.soil] + ([args.options] if args.options else []), deck_folders=("triaxial", "common"))
        starts = start_values(args.start, params, TOOL)
        start = [p.to_unit(starts[p.name]) if p.name in starts else 0.5 for p in params]
        best = search(cands, start, args.budget, args.step)
        if "numbers" not in best:
            raise SystemExit(f"{TOOL}: every one of the {len(cands.history)} candidates failed: no fit")
        runs, stats = repeats(cands, best, args.repeats)
        calibrated = write_outputs(cands, best, stats)
        t = cands.target
        print(f"{TOOL}: best " + " ".join(f"{k}={v:.4g}" for k, v in best["params"].items())
              + f" misfit {best['misfit']:.4g} after {len(cands.history)} candidates; over {len(runs)} packings "
              f"peak {stats['ucs_peak_kPa']['mean']:.0f} ± {stats['ucs_peak_kPa']['sd']:.0f} kPa (q_u {t['q_u_kPa']:.0f}), "
              f"c {stats['c_kPa']['mean']:.0f} ± {stats['c_kPa']['sd']:.0f} kPa ({t['c_kPa']:g}), "
              f"phi {stats['phi_deg']['mean']:.1f} ± {stats['phi_deg']['sd']:.1f} deg ({t['phi_deg']:g})")
        print(f"{TOOL}: wrote {cands.run_dir}/best.liggghts, best.json, search.png, {os.path.basename(calibrated)}")
        return 0
    return run_main(TOOL, body, argv)
