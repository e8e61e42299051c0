#!/usr/bin/python3
"""Unit tier: the pure parts of postprocess/calibrate_joint.py (no LIGGGHTS): the targets read
from a soil fragment, the misfit's terms in units of their tolerances, the candidate's params
fragment (a fitted property replaces the fix in effect, an option neither fragment sets is set
for the soil's pairs, and for the tool's too where the law's default is no value of it), the
packings' seeds, and the search: COBYLA on the unit cube finds the minimum
of a known misfit, and a second search over the same cache runs no candidate again."""
import math
import os
import threading
import types

from clay_workflow.io.deck_io import read_fragment
from clay_workflow.lab import joint_calibration as jc
from clay_workflow.lab.calibration import Param
from clay_workflow.lab.triaxial_cell import is_prime, seed_primes
from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SOIL = os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")
OPTIONS = os.path.join(ROOT, "input", "soils", "options", "shear-calibration.liggghts")

v, props = read_fragment(SOIL)
t = jc.targets(SOIL)
check(abs(t["q_u_kPa"] / v["clayUcsUpperKPa"] - 1) < 1e-6 and t["c_kPa"] == 163 and abs(t["E_MPa"] - 119.82) < 1e-6,
      f"targets of hard-dry: q_u {t['q_u_kPa']:.2f} kPa (fragment {v['clayUcsUpperKPa']}), c {t['c_kPa']}, E {t['E_MPa']}")


def summary(peak, c, phi, e50_mpa):
    # "fit" (every circle) differs from "fit_confined" (sigma3 > 0): the calibration reads the latter
    return {"ucs_peak_kPa": peak, "fit": {"c_kPa": 2 * c, "phi_deg": phi + 10, "c_se_kPa": 1, "phi_se_deg": 1},
            "fit_confined": {"c_kPa": c, "phi_deg": phi, "c_se_kPa": 1, "phi_se_deg": 1},
            "runs": [{"sigma3_target_kPa": 0, "e50_kPa": e50_mpa * 1000, "failed": True},
                     {"sigma3_target_kPa": 50, "e50_kPa": 1.0, "failed": False}],
            "mohr_coulomb_over_ucs": 1.0}


# each target off by exactly its tolerance counts 1 (times its weight)
terms = jc.misfit_terms(jc.numbers(summary(1.1 * t["q_u_kPa"], 0.8 * t["c_kPa"], t["phi_deg"] + 4, 2 * t["E_MPa"])),
                        t, 0.5, 0.1)
check(all(abs(terms[k] - w) < 1e-9 for k, w in (("peak", 1), ("c", 1), ("phi", 0.5), ("e50", 0.1))),
      f"misfit terms in units of the tolerances: {terms}")
n = jc.numbers(summary(300, 100, 25, 12))
check(n["e50_MPa"] == 12 and n["peaked"] == 1 and n["tests"] == 2, f"numbers of a summary: {n}")
# the one-material check from the confined envelope (c 100, phi 25: 2c tan(57.5) = 313.9 kPa)
check(abs(n["mohr_coulomb_over_ucs"] - 2 * 100 * math.tan(math.radians(57.5)) / 300) < 1e-9 and n["c_kPa"] == 100,
      f"c, phi and the Mohr-Coulomb check from the confined circles: {n['mohr_coulomb_over_ucs']:.4f}")

# a cached result is scored with the call's weights; a failed one counts FAILED_MISFIT
cands0 = jc.Candidates(types.SimpleNamespace(soil=SOIL, options=None, run_dir="x", phi_weight=0.0, e50_weight=0.0, packings=1), [])
cached = {"params": {}, "numbers": jc.numbers(summary(t["q_u_kPa"], t["c_kPa"], t["phi_deg"] + 20, 1))}
check(cands0.scored(cached)["misfit"] < 1e-12 and cands0.scored({"error": "x"})["misfit"] == jc.FAILED_MISFIT,
      "a cached result scored with the call's weights (phi weight 0: a 20 deg miss does not count)")

# the parameters a search may move: the law's peratomtypepair table, not its scalars
names = jc.clay_pair_parameters()
check({"clayBondShearRatio", "clayCohesionK3", "clayFrictionOnNetForce"} <= names and "clayStiffnessAlpha" not in names
      and len(names) >= 10, f"model clay's peratomtypepair parameters from src/law/clay_parameters.h: {sorted(names)}")

# the params fragment
work = work_dir("joint")
args = types.SimpleNamespace(soil=SOIL, options=OPTIONS, run_dir=work, phi_weight=1.0, e50_weight=0.1, packings=1)
params = [Param("clayCohesionK3=0.0004:0.0008:log", jc.TOOL), Param("clayBondShearRatio=0.5:1", jc.TOOL),
          Param("clayPlasticStiffnessRatio=0.5:1", jc.TOOL)]
cands = jc.Candidates(args, params)
text = cands.fragment_text({"clayCohesionK3": 0.0005, "clayBondShearRatio": 0.8, "clayPlasticStiffnessRatio": 0.9})
wall_k3 = props["clayCohesionK3"][2][2]
check("unfix clay_clayCohesionK3\n" in text and f"0.0005 0.0005 {wall_k3:.8g} &" in text,
      "k3 replaces the soil fragment's fix, soil pairs only")
check("fix joint_clayBondShearRatio all property/global clayBondShearRatio peratomtypepair 3 &\n   "
      "0.8 0.8 0.8 &\n   0.8 0.8 0.8 &\n   0.8 0.8 0.8\n" in text and "unfix" not in text.split("BondShearRatio")[0][-40:],
      "an option neither fragment sets whose default is 'off': every pair, nothing unfixed")
# an option whose default is a value (sigma_t 0 Pa: the paper's law): the tool's pairs keep it
tensile = jc.Candidates(args, [Param("clayBondTensileStrength=2e5:2e6:log", jc.TOOL)]).fragment_text(
    {"clayBondTensileStrength": 8e5})
check("fix joint_clayBondTensileStrength all property/global clayBondTensileStrength peratomtypepair 3 &\n   "
      "800000 800000 0 &\n   800000 800000 0 &\n   0 0 0\n" in tensile
      and jc.LAW_DEFAULTS.get("clayBondTensileStrength") == 0.0 and "clayBondShearRatio" not in jc.LAW_DEFAULTS
      and jc.LAW_DEFAULTS.get("clayPlasticStiffnessRatio") == 0.5,
      "an option neither fragment sets whose default is a value: the soil's pairs only, the tool's keep the default")
check("unfix opt_clayPlasticStiffnessRatio\n" in text and text.index("fix opt_clayFrictionOnNetForce") < text.index("joint_"),
      "a fitted property the options fragment sets replaces the options' fix, after the options")

# the packings' seeds: primes above LIGGGHTS' 10,000, distinct between packings
s1, s2 = seed_primes(1), seed_primes(2)
check(len(s1) == 20 and all(is_prime(p) and p > 50_000_000 for p in s1 + s2) and not set(s1) & set(s2),
      f"packing seeds: {s1[:3]} ..., {s2[:3]} ...")
check(not is_prime(49979687 * 3) and is_prime(49979687), "is_prime")

# the search on a known misfit (its minimum at 0.3, 0.7 of the unit cube), then replayed
runs = []


def fake_evaluate(values, seed=0):
    u = [p.to_unit(values[p.name]) for p in cands.params]
    key = (jc.candidate_key(values), seed)
    if key not in cache:
        runs.append(key)
        cache[key] = {"params": values, "seed": seed, "misfit": 10 * (u[0] - 0.3) ** 2 + 10 * (u[1] - 0.7) ** 2,
                      "numbers": {"ucs_peak_kPa": 1, "c_kPa": 1, "phi_deg": 1, "e50_MPa": 1, "mohr_coulomb_over_ucs": 1},
                      "terms": {}}
    return cache[key]


cache = {}
cands = jc.Candidates(args, params[:2])
cands.evaluate = fake_evaluate
cands.run_side_by_side = lambda values, seeds: None
best = jc.search(cands, [0.5, 0.5], 30, 0.25)
u = [p.to_unit(best["params"][p.name]) for p in cands.params]
check(math.hypot(u[0] - 0.3, u[1] - 0.7) < 0.05, f"COBYLA finds the known minimum: {u} after {len(runs)} candidates")
first = len(runs)
cands2 = jc.Candidates(args, params[:2])
cands2.evaluate = fake_evaluate
cands2.run_side_by_side = lambda values, seeds: None
best2 = jc.search(cands2, [0.5, 0.5], 30, 0.25)
check(len(runs) == first and best2["params"] == best["params"] and len(cands2.history) == len(cands.history),
      f"a search over the same cache replays it: {len(runs) - first} new candidates")
r, stats = jc.repeats(cands2, best2, 2)
check(len(r) == 3 and stats["c_kPa"]["sd"] == 0 and len(runs) == first + 2, "the best on two more packings")

# several packings per candidate: the means of their numbers, the standard errors of the mean
m = jc.mean_numbers([{"c_kPa": 100, "c_se_kPa": 6, "phi_deg": 4, "peaked": 3, "tests": 4},
                     {"c_kPa": 140, "c_se_kPa": 8, "phi_deg": 10, "peaked": 4, "tests": 4}])
check(m == {"c_kPa": 120, "c_se_kPa": 5, "phi_deg": 7, "peaked": 7, "tests": 8}, f"mean of two packings' numbers: {m}")


def seeded_evaluate(values, seed=0):
    # a packing noise of +-20 kPa in c; packing 1 of a candidate with k3 above 0.0006 fails
    if seed == 1 and values["clayCohesionK3"] > 0.0006:
        return cands3.scored({"params": values, "seed": seed, "error": "ERROR: refused"})
    num = {"ucs_peak_kPa": t["q_u_kPa"], "c_kPa": t["c_kPa"] + (20 if seed == 0 else -20), "c_se_kPa": 1,
           "phi_deg": t["phi_deg"], "phi_se_deg": 1, "e50_MPa": t["E_MPa"], "mohr_coulomb_over_ucs": 1,
           "peaked": 4, "tests": 4}
    return cands3.scored({"params": values, "seed": seed, "numbers": num})


cands3 = jc.Candidates(types.SimpleNamespace(soil=SOIL, options=None, run_dir="x", phi_weight=1.0, e50_weight=0.0,
                                             packings=2), params[:2])
cands3.evaluate = seeded_evaluate
cands3.run_side_by_side = lambda values, seeds: None
two = cands3.evaluate_packings({"clayCohesionK3": 0.0005, "clayBondShearRatio": 0.8})
bad = cands3.evaluate_packings({"clayCohesionK3": 0.0007, "clayBondShearRatio": 0.8})
check(abs(two["numbers"]["c_kPa"] - t["c_kPa"]) < 1e-9 and two["misfit"] < 1e-12 and len(two["packings"]) == 2
      and two["numbers"]["tests"] == 8, f"two packings: the noise averages out (c {two['numbers']['c_kPa']}, misfit {two['misfit']})")
check(bad["misfit"] == jc.FAILED_MISFIT and len(bad["packings"]) == 2, "a candidate one of whose packings fails has failed")
r3, stats3 = jc.repeats(cands3, two, 1)
check(len(r3) == 3 and [x.get("seed") for x in r3] == [0, 1, 2], "repeats after two searched packings: seeds 0, 1, 2")

# the packings of a candidate run side by side, --jobs shared among them, unanalysed (the
# analysis draws with matplotlib, not thread-safe: evaluate() reads the finished tests after);
# a packing with a result is not run again
side = work_dir("joint-side")
cands4 = jc.Candidates(types.SimpleNamespace(soil=SOIL, options=None, run_dir=side, phi_weight=1.0, e50_weight=0.0,
                                             packings=2, jobs=2), params[:2])
cands4.triaxial_args = lambda values, folder, seed, jobs=None: types.SimpleNamespace(seed=seed, jobs=jobs, out=folder, sigma3=[0.0])
barrier = threading.Barrier(2, timeout=20)
calls = []


def fake_run(a, analysed=True):
    calls.append((a.seed, a.jobs, analysed))
    barrier.wait()  # both packings running at once, or a BrokenBarrierError
    return []


real_run, real_numbers = jc.triaxial_cell.run, jc.numbers
jc.triaxial_cell.run = fake_run
try:
    values = {"clayCohesionK3": 0.0005, "clayBondShearRatio": 0.8}
    cands4.run_side_by_side(values, range(2))
    check(sorted(calls) == [(0, 1, False), (1, 1, False)]
          and all(os.path.exists(os.path.join(cands4.folder(values, k), "params.liggghts")) for k in (0, 1)),
          f"two packings side by side, one job each, unanalysed: {sorted(calls)}")
    with open(os.path.join(cands4.folder(values, 1), "result.json"), "w") as f:
        f.write("{}")
    calls.clear()
    cands4.run_side_by_side(values, range(2))
    check(calls == [], f"a packing with a result is not run again; one left runs in evaluate(): {calls}")
    # five packings on two jobs: two at a time with one job each, the fifth alone with both
    cands5 = jc.Candidates(types.SimpleNamespace(soil=SOIL, options=None, run_dir=side, phi_weight=1.0, e50_weight=0.0,
                                                 packings=5, jobs=2), params[:2])
    cands5.triaxial_args = cands4.triaxial_args
    calls.clear()
    jc.triaxial_cell.run = lambda a, analysed=True: calls.append((a.seed, a.jobs, analysed)) or []
    five = {"clayCohesionK3": 0.0006, "clayBondShearRatio": 0.8}
    cands5.run_side_by_side(five, range(5))
    check(sorted(calls) == [(0, 1, False), (1, 1, False), (2, 1, False), (3, 1, False), (4, 2, False)],
          f"five packings on two jobs: {sorted(calls)}")
    # a packing the law refuses (ERROR) is recorded failed side by side and not run again by
    # evaluate(); one killed (no ERROR) is left to evaluate(), which resumes it
    refused = {"clayCohesionK3": 0.0007, "clayBondShearRatio": 0.8}
    calls.clear()

    def refusing_run(a, analysed=True):
        calls.append((a.seed, analysed))
        if a.seed == 1:
            raise jc.RunFailed("liggghts-clay: ERROR: clayBondShearRatio out of range")
        if a.seed == 0 and analysed is False:
            raise jc.RunFailed("liggghts-clay: killed by signal 9")
        return []

    jc.triaxial_cell.run = refusing_run
    jc.numbers = lambda runs: {"ucs_peak_kPa": 1.0}
    cands4.scored = lambda r: r
    cands4.run_side_by_side(refused, range(2))
    first = sorted(calls)
    calls.clear()
    r0, r1 = cands4.evaluate(refused, 0), cands4.evaluate(refused, 1)
    check(first == [(0, False), (1, False)] and calls == [(0, True)]
          and "ERROR" in r1.get("error", "") and "numbers" in r0,
          f"a refused packing recorded once, a killed one resumed by evaluate(): side by side {first}, "
          f"then {calls}; results {r0}, {r1}")
finally:
    jc.triaxial_cell.run, jc.numbers = real_run, real_numbers
finish()
