#!/usr/bin/python3
"""Engine-level (tier 2) and deck-level (tier 3) tests: run liggghts-clay on
the tiny decks in decks/ and compare with the pure law (clay-law-replay).

usage: engine_cases.py CASE --exe build/liggghts-clay --replay build/clay-law-replay [--np N]
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

from clay_workflow.io import liggghts

HERE = os.path.dirname(os.path.abspath(__file__))
DECKS = os.path.join(HERE, "decks")
ENV = dict(liggghts.ENV, OMPI_MCA_rmaps_base_oversubscribe="1")  # 2-rank cases on 1-core runners


class Failure(Exception):
    pass


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        raise Failure(what)


def run_deck(args, workdir, deck, variables=None, np=None, expect_fail=False):
    """Runs one deck in workdir; returns (returncode, combined output)."""
    for f in os.listdir(DECKS):
        shutil.copy(os.path.join(DECKS, f), workdir)
    cmd = [args.exe, "-in", deck, "-echo", "none", "-log", "log.lammps"]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    np = np or args.np
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, errors="replace", env=ENV, timeout=600)
    out = p.stdout + p.stderr
    if p.returncode != 0 and not expect_fail:
        print(out[-3000:])
        raise Failure(f"{deck} failed with exit status {p.returncode}")
    return p.returncode, out


def result_line(out):
    for line in out.splitlines():
        if line.startswith("RESULT"):
            w = line.split()[1:]
            return {w[i]: float(w[i + 1]) for i in range(0, len(w), 2)}
    raise Failure("no RESULT line in the output")


def replay(args, params, rows):
    cmd = [args.replay] + [str(x) for kv in params.items() for x in kv]
    text = "".join(" ".join(repr(x) for x in row) + "\n" for row in rows)
    p = subprocess.run(cmd, input=text, capture_output=True, text=True, check=True)
    return [tuple(float(x) for x in line.split()) for line in p.stdout.splitlines()]


def sphere_mass(d=0.01, rho=2000.0):
    return rho * math.pi * d ** 3 / 6


# ---------------------------------------------------------------- cases
def case_restitution(args, tmp):
    for beta in (0.1, 0.3):
        for tangential in ("clay", "history"):
            _, out = run_deck(args, tmp, "collision.liggghts",
                              {"beta": beta, "tangential": tangential})
            warned = "bonded contacts lose the cohesive shear strength" in out
            check(warned == (tangential != "clay"),
                  f"tangential {tangential}: the warning about the lost cohesive shear strength "
                  f"is {'given' if warned else 'not given'}")
            r = result_line(out)
            e = (r["v2"] - r["v1"]) / (2 * 0.5)
            expected = math.exp(-math.pi * beta / math.sqrt(1 - beta * beta))
            check(abs(e / expected - 1) < 0.02,
                  f"restitution beta={beta} tangential {tangential}: {e:.4f} vs {expected:.4f}")


def case_rolling(args, tmp):
    for rolling in ("cdt", "epsd2"):
        _, out = run_deck(args, tmp, "collision.liggghts", {"beta": 0.2, "rolling": rolling})
        r = result_line(out)
        check(r["v1"] < 0 < r["v2"], f"rolling_friction {rolling}: the spheres rebound")


def pull_params(c, epsE, k3, epsB=0.0):
    return {"--youngs": 5e6, "--poisson": 0.3, "--friction": 0.5, "--damping": 0.0,
            "--cohesion": c, "--elastic-limit": epsE, "--k3": k3, "--breakage-limit": epsB,
            "--ra": 0.005, "--rb": 0.005, "--meff": sphere_mass() / 2}


def read_pull(path):
    rows = []
    with open(path) as f:
        for line in f:
            x1, x2, vx2, fx1 = (float(w) for w in line.split())
            rows.append((0.01 - (x2 - x1), -vx2, fx1))
    return rows


def compare_with_law(args, rows, params, label):
    law = replay(args, params, [(d, r) for d, r, _ in rows])
    fmax = max(abs(f) for _, _, f in rows)
    worst = max(abs(-f_engine - f_law[0]) for (_, _, f_engine), f_law in zip(rows, law))
    # fx on sphere 1 is minus the normal force (sphere 2 sits on +x)
    check(worst < 1e-6 * fmax + 1e-12,
          f"{label}: engine force matches the law (worst {worst:.3g} N of {fmax:.3g} N)")
    return law


def case_pull_apart(args, tmp):
    v = {"c": 1e4, "epsE": 0.001, "k3": 0.01, "epsB": 0.0005, "amp": -4e-5}
    run_deck(args, tmp, "pull_apart.liggghts", v)
    rows = read_pull(os.path.join(tmp, "pull.txt"))
    law = compare_with_law(args, rows, pull_params(1e4, 0.001, 0.01, 0.0005),
                           f"bonded pair pulled apart, {args.np} rank(s)")
    states = [s for *_, s in law]
    check(1 in states and 2 in states, "the cycle forms a bond and breaks it")
    check(min(f for f, *_ in law) < 0, "the bond carried tension")
    dmin = min(d for d, _, _ in rows)
    check(dmin < 0, f"the spheres separated beyond touching (min overlap {dmin:.2e} m)")
    first = rows.index(next(r for r in rows if r[0] < 0))
    recontact = [i for i in range(first, len(rows)) if rows[i][0] > 0]
    check(len(recontact) > 0, "the spheres re-contacted")
    # the same cycle with a bond tensile strength of its own, twice the bond eq. 6 forms at
    # this cycle's 4e-5 m: sigma_t 8 kPa on A_int = pi (5 mm)^2 is F_t 0.628 N against
    # kc delta_max = 0.314 N; the engine follows the law and the bond pulls with F_t
    sigt = 8e3
    run_deck(args, tmp, "pull_apart.liggghts", dict(v, sigt=sigt, out="pull_sigt.txt"))
    rows_t = read_pull(os.path.join(tmp, "pull_sigt.txt"))
    law_t = compare_with_law(args, rows_t, dict(pull_params(1e4, 0.001, 0.01, 0.0005),
                                                **{"--bond-tensile-strength": sigt}),
                             f"bond tensile strength 8 kPa, {args.np} rank(s)")
    ft = sigt * math.pi * 0.005 ** 2
    tension_paper = -min(f for f, *_ in law)
    tension = -min(f for f, *_ in law_t)
    check(abs(tension - ft) < 1e-9 * ft and tension > 1.9 * tension_paper,
          f"the bond's pull-off force is F_t = sigma_t A_int = {ft:.4g} N ({tension:.4g} N; "
          f"eq. 6 alone {tension_paper:.4g} N)")


# the shear variants of case_shear: (deck variables, clay-law-replay options, bond state after
# sliding, the force it slides at from the law's F_rep and F_coh (mu = 0.5), what it checks)
SHEAR_VARIANTS = {
    "ductile (paper)": ({}, {}, 1, lambda rep, coh: 0.5 * rep + coh, "mu F_rep + F_coh"),
    "brittle": ({"brittle": 1}, {"--brittle": 1}, 2, lambda rep, coh: 0.5 * rep, "mu F_rep, bond broken"),
    "friction on the net force": ({"fnet": 1}, {"--friction-net": 1}, 1,
                                  lambda rep, coh: 0.5 * max(0.0, rep - coh) + coh, "mu max(0, F_rep - F_coh) + F_coh"),
    "bond shear ratio 0.4, friction on the net force": (
        {"rs": 0.4, "fnet": 1}, {"--bond-shear-ratio": 0.4, "--friction-net": 1}, 2,
        lambda rep, coh: 0.5 * rep, "mu F_rep after the bond broke"),
    "cohesion strain limit 0.002": ({"epsc": 0.002}, {"--cohesion-strain-limit": 0.002}, 1,
                                    lambda rep, coh: 0.5 * rep + coh, "mu F_rep + F_coh(delta_c)"),
}


def case_shear(args, tmp):
    """A bonded contact sheared at constant overlap until it slides, with the
    paper's ductile bond, with brittle bonds (clayBrittleBond 1) and with each
    shear option: every step's normal and shear force against the law, and the
    force it slides at."""
    c, epsE, k3, delta0, r, dt = 1e4, 0.001, 0.01, 4e-5, 0.005, 1e-6
    cohesion = {}
    for i, (label, (deck, opts, state, slides_at, what)) in enumerate(SHEAR_VARIANTS.items()):
        out = f"shear{i}.txt"
        variables = {"c": c, "epsE": epsE, "k3": k3, "delta0": delta0, "out": out, **deck}
        run_deck(args, tmp, "shear.liggghts", variables)
        rows = []
        with open(os.path.join(tmp, out)) as f:
            for line in f:
                dx, wz, fx1, fy1 = (float(w) for w in line.split())
                delta = 2 * r - dx
                # LIGGGHTS' contact-point lever arm is r - delta/2
                rows.append((delta, 0.0, wz * (r - delta / 2), fx1, fy1))
        params = dict(pull_params(c, epsE, k3), **{"--shear-dt": dt}, **opts)
        law = replay(args, params, [(d, 0.0, v) for d, _, v, _, _ in rows])
        fmax = max(abs(l[0]) for l in law) + max(abs(l[4]) for l in law)
        worst_n = max(abs(-fx - l[0]) for (*_, fx, _), l in zip(rows, law))
        worst_t = max(abs(abs(fy) - abs(l[4])) for (*_, fy), l in zip(rows, law))
        check(worst_n < 1e-6 * fmax and worst_t < 1e-6 * fmax,
              f"{label}: engine normal and shear force match the law every step "
              f"(worst {worst_n:.2g} N, {worst_t:.2g} N of {fmax:.2g} N)")
        check(law[-1][3] == state, f"{label}: bond state after sliding is {law[-1][3]:g} (expected {state})")
        rep, coh = law[-1][1], law[2][2]
        cohesion[label] = coh
        s = abs(rows[-1][4])
        check(abs(s - slides_at(rep, coh)) < 1e-6 * s,
              f"{label}: slides at {what} = {slides_at(rep, coh):.4g} N ({s:.4g} N)")
        if state == 2:
            n = -rows[-1][3]
            check(abs(n - rep) < 1e-6 * rep, f"{label}: the normal force lost its attraction ({n:.4g} N = F_rep)")
    capped, paper = cohesion["cohesion strain limit 0.002"], cohesion["ductile (paper)"]
    check(abs(capped / paper - 0.5) < 1e-6,
          f"the strain limit 0.002 halves F_coh of a contact pressed to 0.004 ({capped:.4g} N of {paper:.4g} N)")


def read_bending(path):
    with open(path) as f:
        return [tuple(float(w) for w in line.split()) for line in f]


def bending_increments(rows):
    """The per-step growth of the torque on sphere 1 while the bond holds (until it breaks:
    the torque falls to 0), the step it broke at (an index of rows, or None) and the rows."""
    broke = next((n for n in range(1, len(rows)) if rows[n - 1][0] > 0 and rows[n][0] == 0.0), None)
    held = rows[:broke] if broke else rows
    return [b[0] - a[0] for a, b in zip(held, held[1:])], broke


def case_bending(args, tmp):
    """rolling_friction clay: a bonded pair rolled on each other at a constant rate (no slip):
    the bond's moment grows by kr * (relative rotation) each step, kr = kn a^2/4, a = lambda_b r,
    and the bond breaks at M_b = r_b F_rep a/4, losing its attraction; the same on a wall against
    the run without bending; a pair style whose pairs have r_b > 0 without rolling_friction
    clay is an error naming the parameter (docs/contact-model.md, bond bending); the log names
    the generic loop it runs on, and clayLoop own is refused for it."""
    r, dt, period, E = 0.005, 1e-6, 0.5, 5e6
    w = 2 * math.pi / period
    kn = E * math.pi * r / 2                        # eq. 2 for equal spheres of one modulus, H = 1
    for rb, lam in ((1.0, 1.0), (0.5, 0.5)):
        out = f"bending_{rb}_{lam}.txt"
        run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": rb,
                                                  "lambda": lam, "rolling": "clay", "out": out})
        rows = read_bending(os.path.join(tmp, out))
        inc, broke = bending_increments(rows)
        kr = kn * (lam * r) ** 2 / 4
        expect = kr * 2 * w * dt
        worst = max(abs(d - expect) for d in inc)
        check(len(inc) > 10 and worst < 1e-6 * expect and abs(rows[0][0]) <= 2 * expect,
              f"r_b {rb}, lambda_b {lam}: the moment grows by kr 2w dt = {expect:.4g} N m a step "
              f"(worst {worst:.2g}, {len(inc)} steps)")
        check(broke is not None, f"r_b {rb}, lambda_b {lam}: the bond breaks in bending")
        if broke is None:
            continue
        # the attraction acts in the step the bond breaks (the normal force comes first) and
        # is gone from the next one on: F_n = F_rep - F_coh before, F_rep after
        f_rep = -rows[broke + 1][1]
        f_net = -rows[broke - 1][1]
        strength = rb * f_rep * lam * r / 4
        check(rows[broke - 1][0] <= strength < rows[broke - 1][0] + 1.000001 * expect,
              f"r_b {rb}, lambda_b {lam}: it breaks at M_b = r_b F_rep a/4 = {strength:.4g} N m "
              f"(last moment held {rows[broke - 1][0]:.4g} N m)")
        check(f_net < f_rep - 0.1 * f_rep and all(abs(-row[1] - f_rep) < 1e-9 * f_rep for row in rows[broke + 1:]),
              f"r_b {rb}: the attraction is gone with the bond (F_n {f_net:.4g} N before, {f_rep:.4g} N after)")
    # on a wall: the bending part is the difference to the run without it (the shear spring
    # of the slipping sphere is the same in both until the bond breaks)
    runs = {}
    for rb in (1.0, 0.0):
        out = f"bending_wall_{rb}.txt"
        run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": rb,
                                                  "rolling": "clay", "wall": 1, "out": out})
        runs[rb] = read_bending(os.path.join(tmp, out))
    kr_wall = E / 2 * math.pi * r * r ** 2 / 4     # kn = E_a E_b/(E_a+E_b) pi r on a wall
    diff = [a[0] - b[0] for a, b in zip(runs[1.0], runs[0.0])]
    steps = [b - a for a, b in zip(diff[:50], diff[1:51])]
    worst = max(abs(d - kr_wall * w * dt) for d in steps)
    check(worst < 1e-6 * kr_wall * w * dt,
          f"on a wall: the bending moment grows by kr w dt = {kr_wall * w * dt:.4g} N m a step (worst {worst:.2g})")
    # rolling_friction clay runs on LIGGGHTS' generic loop, and the log says so; asking it for
    # the own loop is an error, not a silent fall-back
    code, out = run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": 1.0,
                                                         "rolling": "clay", "steps": 10})
    lines = loop_lines(out)
    check(len(lines) == 1 and "generic LIGGGHTS loop" in lines[0],
          f"rolling_friction clay: the log names the generic loop once: {lines!r}")
    code, out = run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": 1.0,
                                                         "rolling": "clay", "steps": 10,
                                                         "loopWords": "clayLoop own"}, expect_fail=True)
    err = [l for l in out.splitlines() if "ERROR" in l]
    check(code != 0 and err and "clayLoop own" in err[0] and "generic loop" in err[0],
          f"clayLoop own with rolling_friction clay is an error naming the loop: {err[0] if err else out[-300:]!r}")
    code, out = run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": 1.0,
                                                         "rolling": "clay", "steps": 10,
                                                         "loopWords": "clayLoop generic"})
    check(code == 0, "clayLoop generic with rolling_friction clay runs")
    code, out = run_deck(args, tmp, "bending.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "rb": 1.0,
                                                         "rolling": "off", "steps": 10}, expect_fail=True)
    err = [l for l in out.splitlines() if "ERROR" in l]
    check(code != 0 and err and "clayBondBendingRatio" in err[0] and "rolling_friction clay" in err[0],
          f"r_b > 0 without rolling_friction clay is an error naming it: {err[0] if err else out[-300:]!r}")


def case_growth(args, tmp):
    """clayBondGrowth 0 after a first press: the bond keeps the strength of the first press
    (its largest tension k_c delta1) while the paper's bond grows with the second press to
    k_c delta2; the repulsion is the same in both (docs/contact-model.md, bonds formed by the
    preparation only)."""
    tension, pressed = {}, {}
    for growth in (1, 0):
        out = f"growth{growth}.txt"
        run_deck(args, tmp, "growth.liggghts", {"c": 1e4, "epsE": 0.001, "k3": 0.01, "growth": growth,
                                                 "out": out})
        rows = read_bending(os.path.join(tmp, out))
        tension[growth] = max(f for _, f in rows)
        pressed[growth] = min(f for _, f in rows)
    # overlaps 2e-5 and 4e-5 m of D_eq = 10 mm: the bond's tension in proportion to them
    ratio = tension[0] / tension[1]
    check(abs(ratio - 0.5) < 2e-3, f"the bond kept from the first press holds {ratio:.4f} of the grown "
          f"bond's tension (k_c 2e-5 against k_c 4e-5: 0.5; {tension[0]:.4g} N, {tension[1]:.4g} N)")
    # at the deepest press the repulsion is the same; the grown bond pulls back by k_c (delta2 - delta1) more
    extra = (-pressed[0]) - (-pressed[1])
    check(abs(extra - (tension[1] - tension[0])) < 1e-6 * tension[1],
          f"the same repulsion at the deepest press, less the grown bond's extra attraction "
          f"({-pressed[0]:.4g} N against {-pressed[1]:.4g} N of compression: {extra:.4g} N)")


def case_wall_check_types(args, tmp):
    """The attraction-against-plastic-stiffness check of a mesh wall applies to
    the pairs with the mesh's type (fix mesh/surface ... type 2), not to the
    soil pair: a cohesion that two spheres allow (k_c/k_p = 0.7) runs beside a
    steel mesh, one beyond the limit (1.2) stops naming the sphere pair."""
    write_plane(os.path.join(tmp, "plane.stl"))
    # spheres: k_c/k_p = 2 c mu/(k3 E lambda_p) = 2 c 0.5/(1 x 5e6 x 0.5) = c/2.5e6
    for ratio, ok in ((0.7, True), (1.2, False)):
        rc, out = run_deck(args, tmp, "wall.liggghts",
                           {"c": ratio * 2.5e6, "epsE": 0.01, "k3": 1.0, "Ewall": 2e11,
                            "stl": "plane.stl", "out": f"wall_{ratio}.txt"},
                           expect_fail=not ok)
        err = [line for line in out.splitlines() if "ERROR" in line]
        if ok:
            check(rc == 0, f"k_c/k_p = {ratio} for the spheres runs beside a steel mesh of type 2")
        else:
            check(rc != 0 and err and "types 1-1" in err[0] and "sphere on wall" not in err[0],
                  f"k_c/k_p = {ratio} stops, naming the sphere pair: {err[0] if err else out[-300:]!r}")


def case_ranks(args, tmp):
    """Same deck, 1 and 2 ranks: the contact straddles the processor boundary."""
    v = {"c": 1e4, "epsE": 0.001, "k3": 0.01, "epsB": 0.0005, "out": "pull1.txt"}
    run_deck(args, tmp, "pull_apart.liggghts", v, np=1)
    v["out"] = "pull2.txt"
    _, out = run_deck(args, tmp, "pull_apart.liggghts", v, np=2)
    check("2 by 1 by 1 MPI processor grid" in out, "the 2-rank run splits the box along x")
    a = read_pull(os.path.join(tmp, "pull1.txt"))
    b = read_pull(os.path.join(tmp, "pull2.txt"))
    check(len(a) == len(b), "same number of steps")
    worst = max(abs(x[2] - y[2]) for x, y in zip(a, b))
    check(worst == 0.0, f"1 and 2 ranks give the same forces (worst {worst:.3g} N)")


def write_plane(path, z=-0.045, half=0.045):
    with open(path, "w") as f:
        f.write("solid plane\n")
        for tri in (((-half, -half), (half, -half), (half, half)),
                    ((-half, -half), (half, half), (-half, half))):
            f.write(" facet normal 0 0 1\n  outer loop\n")
            for x, y in tri:
                f.write(f"   vertex {x} {y} {z}\n")
            f.write("  endloop\n endfacet\n")
        f.write("endsolid plane\n")


def case_wall(args, tmp):
    """A sphere settles on a mesh of its own modulus (soft) and on a steel one
    (rigid limit): every step's contact force matches the wall law, and the
    rest overlap is m g / kn with kn = pi R E E_w/(E + E_w) (the sphere's
    segment in series with the wall's)."""
    write_plane(os.path.join(tmp, "plane.stl"))
    r, zplane, e = 0.005, -0.045, 5e6
    for ewall in (e, 2e11):
        for c, k3 in ((0.0, 1.0), (1e4, 0.01)):
            _, out = run_deck(args, tmp, "wall.liggghts", {"beta": 0.5, "c": c, "k3": k3, "Ewall": ewall})
            res = result_line(out)
            m = res["m"]
            rows = []
            for line in open(os.path.join(tmp, "wall.txt")):
                z, vz, fz = (float(w) for w in line.split())
                # velocity Verlet: the force was computed with the half-step velocity
                v_half = vz - fz / m * 0.5e-6
                rows.append((r - (z - zplane), -v_half, fz + m * 9.81))  # overlap, rate, contact force
            law = replay(args, {"--youngs": e, "--youngs-b": ewall, "--poisson": 0.3, "--friction": 0.5,
                                "--damping": 0.5, "--cohesion": c, "--elastic-limit": 0.5, "--k3": k3,
                                "--ra": r, "--rb": 0.0, "--meff": m}, [(d, v) for d, v, _ in rows])
            fmax = max(abs(f) for *_, f in rows)
            worst = max(abs(f - l[0]) for (_, _, f), l in zip(rows, law))
            check(worst < 1e-6 * fmax + 1e-12,
                  f"sphere on a mesh, E_wall={ewall:g}, c={c}: contact force matches the wall law "
                  f"(worst {worst:.3g} N of {fmax:.3g} N)")
            check(abs(res["vz"]) < 1e-5, f"sphere at rest on the mesh (vz {res['vz']:.2e})")
            if ewall == e and c == 0:
                # the same deck with tangential history: a pair style and a wall, one warning
                _, hist = run_deck(args, tmp, "wall.liggghts", {"beta": 0.5, "c": c, "k3": k3, "Ewall": ewall,
                                                                 "tangential": "history"})
                n = hist.count("bonded contacts lose the cohesive shear strength")
                check(n == 1, f"tangential history on a pair style and a wall: the warning is given once ({n})")
            if c == 0:
                overlap = r - (res["z"] - zplane)
                kn = math.pi * r * r / (r / e + r / ewall)  # eq. 2 on a wall: segments in series
                check(abs(overlap / (m * 9.81 / kn) - 1) < 0.01,
                      f"rest overlap on the mesh (E_wall={ewall:g}) {overlap:.4e} m vs m g/kn {m * 9.81 / kn:.4e} m")


def write_blade(path, x=-0.036, half_y=0.02, z_lo=-0.035, z_hi=0.0):
    """A vertical plate facing +x (the blade of loop_bed.liggghts)."""
    corners = ((x, -half_y, z_lo), (x, half_y, z_lo), (x, half_y, z_hi), (x, -half_y, z_hi))
    with open(path, "w") as f:
        f.write("solid blade\n")
        for tri in ((0, 1, 2), (0, 2, 3)):
            f.write(" facet normal 1 0 0\n  outer loop\n")
            for c in tri:
                f.write("   vertex {} {} {}\n".format(*corners[c]))
            f.write("  endloop\n endfacet\n")
        f.write("endsolid blade\n")


def loop_lines(out):
    return [line for line in out.splitlines() if "contacts computed by" in line]


def case_own_loop(args, tmp):
    """The plug-in's own contact loop against LIGGGHTS' generic loop on a bed cut
    by a blade (two sphere sizes, floor and mesh walls, contacts that yield, bond,
    slide and break): every particle's position, velocity, force and torque and
    the blade's force bit for bit, on 1 and on 2 ranks; the log names the loop;
    a compute pair/gran/local sends its steps to the generic loop, unchanged
    results; a loop that does not exist is an error naming it."""
    write_blade(os.path.join(tmp, "plate.stl"))

    def run(loop, np, label, **extra):
        out = f"{label}_{loop}_{np}.dump"
        rc, text = run_deck(args, tmp, "loop_bed.liggghts", {"loop": loop, "out": out, **extra}, np=np)
        with open(os.path.join(tmp, out)) as f:
            dump = f.read().split("ITEM: ATOMS", 1)[1]
        with open(os.path.join(tmp, "blade_" + out)) as f:
            blade = f.read()
        return dump, blade, text

    variants = {"paper": {}, "bond shear 0.4, friction on the net force": {"rs": 0.4, "fnet": 1}}
    for label, extra in variants.items():
        key = "bs" if extra else "paper"
        for np in (1, 2):
            own, own_blade, own_log = run("own", np, key, **extra)
            gen, gen_blade, gen_log = run("generic", np, key, **extra)
            check(own == gen and own_blade == gen_blade,
                  f"{label}, {np} rank(s): own and generic loop agree bit for bit "
                  f"({own.count(chr(10)) - 1} particles, blade force {own_blade.split()[-1]} N)")
            check(any("LIGGGHTS-Clay's own loop" in line for line in loop_lines(own_log))
                  and any("generic LIGGGHTS loop (clayLoop generic)" in line for line in loop_lines(gen_log)),
                  f"{label}, {np} rank(s): the log names the loop of each run")
            peak = max(abs(float(w)) for w in own_blade.split())
            check(peak > 0.05, f"{label}, {np} rank(s): the blade cuts the bed (peak force {peak:.3g} N)")
    own, own_blade, own_log = run("own", 1, "local", local=1)
    gen, gen_blade, _ = run("generic", 1, "local", local=1)
    lines = loop_lines(own_log)
    check(own == gen and own_blade == gen_blade
          and any("generic LIGGGHTS loop (compute pair/gran/local)" in line for line in lines)
          and any("own loop" in line for line in lines),
          f"with compute pair/gran/local the sampled steps run on the generic loop, same results: {lines}")
    rc, out = run_deck(args, tmp, "loop_bed.liggghts", {"loop": "fast", "steps": 0}, expect_fail=True)
    err = [line for line in out.splitlines() if "ERROR" in line]
    check(rc != 0 and err and "clayLoop fast" in err[0] and "own" in err[0] and "generic" in err[0],
          f"clayLoop fast stops naming the keyword and its values: {err[0] if err else out[-300:]!r}")


def case_restart(args, tmp):
    v = {"c": 1e4, "epsE": 0.001, "k3": 0.01, "epsB": 0.0}
    run_deck(args, tmp, "restart_write.liggghts", v)
    run_deck(args, tmp, "restart_read.liggghts", v)
    a = open(os.path.join(tmp, "continued_direct.txt")).read().split("\n")
    b = open(os.path.join(tmp, "continued_restart.txt")).read().split("\n")
    check(len(a) > 100 and len(a) == len(b), f"both continuations ran ({len(a)} lines)")
    fx = [float(line.split()[1]) for line in a if line]
    # fx on sphere 1 > 0 means sphere 2 pulls it: tension, which only a bond carries
    check(max(fx) > 0, f"the bond carries tension after the restart (max {max(fx):.3g} N)")
    fy = [float(line.split()[2]) for line in a if line]
    check(max(abs(f) for f in fy) > 0, "the shear spring carries force across the restart")
    same = sum(1 for x, y in zip(a, b) if x == y)
    check(same == len(a), f"restart continues exactly ({same}/{len(a)} lines identical)")


# bad input: (what, deck edits) -> the error must name the parameter
def with_pairs(*fixes):
    """A deck edit that adds 2 x 2 peratomtypepair fixes (NAME, value for every pair) after the
    materials' breakage line."""
    lines = ["fix m_eb all property/global clayBreakageLimit peratomtypepair 2 0 0 0 0"]
    lines += [f"fix m_{name} all property/global {name} peratomtypepair 2 " + " ".join([str(v)] * 4)
              for name, v in fixes]
    return {"line": ("m_eb", "\n".join(lines))}


BAD = [
    ("missing youngsModulus", {"drop": "m_E"}, "youngsModulus"),
    ("missing clayCohesion", {"drop": "m_c"}, "clayCohesion"),
    ("missing clayElasticLimit", {"drop": "m_ee"}, "clayElasticLimit"),
    ("missing clayDampingRatio", {"drop": "m_beta"}, "clayDampingRatio"),
    ("missing coefficientFriction", {"drop": "m_mu"}, "coefficientFriction"),
    ("missing poissonsRatio", {"drop": "m_nu"}, "poissonsRatio"),
    ("nu = 0.5", {"line": ("m_nu", "fix m_nu all property/global poissonsRatio peratomtype 0.5 0.3")}, "poissonsRatio"),
    ("nu < 0", {"line": ("m_nu", "fix m_nu all property/global poissonsRatio peratomtype -0.1 0.3")}, "poissonsRatio"),
    ("beta = 1", {"var": {"beta": 1.0}}, "clayDampingRatio"),
    ("beta < 0", {"var": {"beta": -0.1}}, "clayDampingRatio"),
    ("E < 0", {"var": {"E": -5e6}}, "youngsModulus"),
    ("cohesion < 0", {"var": {"c": -1.0}}, "clayCohesion"),
    ("elastic limit 0", {"var": {"epsE": 0.0}}, "clayElasticLimit"),
    ("k3 = 0", {"var": {"k3": 0.0, "c": 1e3}}, "clayCohesionK3"),
    ("breakage >= elastic", {"var": {"epsB": 0.6}}, "clayBreakageLimit"),
    ("brittle bond switch 0.5", with_pairs(("clayBrittleBond", 0.5)), "clayBrittleBond"),
    ("bond shear ratio with brittle bonds", with_pairs(("clayBrittleBond", 1), ("clayBondShearRatio", 0.5)),
     "clayBondShearRatio = 0.5 with clayBrittleBond 1"),
    ("bond shear ratio 0", with_pairs(("clayBondShearRatio", 0)), "clayBondShearRatio"),
    ("friction switch 0.5", with_pairs(("clayFrictionOnNetForce", 0.5)), "clayFrictionOnNetForce"),
    ("bond growth switch 0.5", with_pairs(("clayBondGrowth", 0.5)), "clayBondGrowth"),
    ("bending ratio -1", with_pairs(("clayBondBendingRatio", -1)), "clayBondBendingRatio"),
    ("cohesion strain limit 0", with_pairs(("clayCohesionStrainLimit", 0)), "clayCohesionStrainLimit"),
    ("bond tensile strength < 0", with_pairs(("clayBondTensileStrength", -1)), "clayBondTensileStrength"),
    ("misspelt parameter", with_pairs(("clayCohesionk3", 0.01)),
     "clayCohesionk3 is not a parameter of model clay (a name that starts with 'clay' is read as one); "
     "did you mean clayCohesionK3"),
    # the library's own parser rejects an unknown model keyword; its message
    # does not name the keyword (pair_gran_proxy.cpp), see docs/contact-model.md
    ("unknown model keyword", {"var": {"tangential": "clayy"}}, "Invalid model specified"),
    # two 10 mm spheres, E 5 MPa: kn = E pi r^2/(2r), meff = m/2, limit 2 sqrt(meff/kn) = 2.31e-4 s
    ("time step above the stability limit", {"timestep": "3e-4"}, "stability limit 0.00023"),
]


def case_bad_input(args, tmp):
    base = open(os.path.join(DECKS, "collision.liggghts")).read()
    mats = open(os.path.join(DECKS, "materials.liggghts")).read()
    for what, edit, name in BAD:
        work = tempfile.mkdtemp(dir=tmp)
        run_dir_files = dict(edit)
        m = mats
        if "drop" in run_dir_files:
            m = "\n".join(l for l in m.splitlines() if f" {run_dir_files['drop']} " not in l)
        if "line" in run_dir_files:
            fid, new = run_dir_files["line"]
            m = "\n".join(new if f" {fid} " in l else l for l in m.splitlines())
        for f in os.listdir(DECKS):
            shutil.copy(os.path.join(DECKS, f), work)
        with open(os.path.join(work, "materials_bad.liggghts"), "w") as f:
            f.write(m + "\n")
        with open(os.path.join(work, "bad.liggghts"), "w") as f:
            f.write(base.replace("include materials.liggghts", "include materials_bad.liggghts")
                    .replace("run 20000", "run 10")
                    .replace("timestep 1e-6", "timestep " + edit.get("timestep", "1e-6")))
        cmd = [args.exe, "-in", "bad.liggghts", "-echo", "none", "-log", "none"]
        for k, v in edit.get("var", {}).items():
            cmd += ["-var", k, str(v)]
        p = subprocess.run(cmd, cwd=work, capture_output=True, text=True, errors="replace", env=ENV, timeout=120)
        out = p.stdout + p.stderr
        err = [l for l in out.splitlines() if "ERROR" in l]
        check(p.returncode != 0 and err and name in err[0],
              f"bad input ({what}) stops with an error naming {name}: {err[0] if err else out[-300:]!r}")
        if name in {s for s in ("youngsModulus", "poissonsRatio", "clayDampingRatio", "clayCohesion")}:
            check("unit" in err[0] and "range" in err[0], "  ... and gives unit and range")


def case_timestep_limit(args, tmp):
    """Just below the stability limit of the stiffest contact a deck runs and
    reports t_c, with one warning that the step is coarser than t_c/10; at t_c/15
    (the decks') no warning; just above the limit it stops before the first step."""
    r, m = 0.005, sphere_mass()
    limit = 2 * math.sqrt((m / 2) / (5e6 * math.pi * r * r / (2 * r)))
    base = open(os.path.join(DECKS, "collision.liggghts")).read()
    tc_time = math.pi * math.sqrt((m / 2) / (5e6 * math.pi * r * r / (2 * r)))
    for dt, ok in ((0.98 * limit, True), (tc_time / 15, True), (1.02 * limit, False)):
        work = tempfile.mkdtemp(dir=tmp)
        for f in os.listdir(DECKS):
            shutil.copy(os.path.join(DECKS, f), work)
        with open(os.path.join(work, "dt.liggghts"), "w") as f:
            f.write(base.replace("run 20000", "run 10").replace("timestep 1e-6", f"timestep {dt!r}"))
        p = subprocess.run([args.exe, "-in", "dt.liggghts", "-echo", "none", "-log", "none"], cwd=work,
                           capture_output=True, text=True, errors="replace", env=ENV, timeout=120)
        out = p.stdout + p.stderr
        if ok:
            tc = [l for l in out.splitlines() if "model clay: stiffest contact" in l]
            check(p.returncode == 0 and tc and "sphere-sphere types 1-1" in tc[0],
                  f"dt = {dt:.3g} s runs and reports the stiffest contact: {tc[0] if tc else out[-300:]!r}")
            coarse = [l for l in out.splitlines() if "is coarser than t_c/10" in l]
            if dt > tc_time / 10:
                check(len(coarse) == 1, f"dt = t_c/{tc_time / dt:.2g} warns once that it is coarser than t_c/10: "
                                        f"{coarse[0] if coarse else out[-300:]!r}")
            else:
                check(not coarse, f"dt = t_c/{tc_time / dt:.3g} gives no coarse-step warning")
        else:
            err = [l for l in out.splitlines() if "ERROR" in l]
            check(p.returncode != 0 and err and "stability limit" in err[0] and "Step" not in out,
                  f"dt = 1.02 x limit stops before the first step: {err[0] if err else out[-300:]!r}")


def case_defaults_only(args, tmp):
    """A deck with only the seven required parameters runs; without k3 it stops."""
    base = open(os.path.join(DECKS, "collision.liggghts")).read()
    mats = "\n".join(l for l in open(os.path.join(DECKS, "materials.liggghts")).read().splitlines()
                     if " m_eb " not in l)
    for f in os.listdir(DECKS):
        shutil.copy(os.path.join(DECKS, f), tmp)
    open(os.path.join(tmp, "six.liggghts"), "w").write(mats + "\n")
    # two more runs: each reads the parameters again, the message stays one
    open(os.path.join(tmp, "deck.liggghts"), "w").write(
        base.replace("include materials.liggghts", "include six.liggghts") + "\nrun 10\nrun 10\n")
    p = subprocess.run([args.exe, "-in", "deck.liggghts", "-echo", "none", "-log", "none",
                        "-var", "c", "1e4", "-var", "epsE", "0.01"],
                       cwd=tmp, capture_output=True, text=True, errors="replace", env=ENV, timeout=120)
    check(p.returncode == 0 and "RESULT" in p.stdout, "a deck with only the seven required parameters runs")
    said = p.stdout.count("parameters not set, defaults used:")
    check(said == 1 and "clayStiffnessAlpha" in p.stdout,
          f"the defaults in effect are said once, with their names (said {said} times)")
    no_k3 = "\n".join(l for l in mats.splitlines() if " m_k3 " not in l)
    open(os.path.join(tmp, "six.liggghts"), "w").write(no_k3 + "\n")
    p = subprocess.run([args.exe, "-in", "deck.liggghts", "-echo", "none", "-log", "none",
                        "-var", "c", "1e4", "-var", "epsE", "0.01"],
                       cwd=tmp, capture_output=True, text=True, errors="replace", env=ENV, timeout=120)
    err = [l for l in (p.stdout + p.stderr).splitlines() if "ERROR" in l]
    check(p.returncode != 0 and err and "required parameter clayCohesionK3" in err[0],
          f"without clayCohesionK3 the deck stops, naming it: {err[0] if err else p.stdout[-300:]!r}")


def case_unequal_spheres(args, tmp):
    """The pull-apart cycle (load past the elastic limit, unload, pull apart,
    re-contact) on spheres of radii 2 and 8 mm: the engine's force follows the
    law, and the bond's kc/kp is that of equal spheres (0.4 here), so the
    plastic loading of a contact four times as unequal is as stable."""
    base = open(os.path.join(DECKS, "pull_apart.liggghts")).read()
    ra, rb = 0.002, 0.008
    deck = (base.replace("create_atoms 1 single -0.005 0 0", f"create_atoms 1 single {-ra!r} 0 0")
            .replace("create_atoms 1 single 0.005 0 0", f"create_atoms 1 single {rb!r} 0 0")
            .replace("set atom 1 diameter 0.01", f"set atom 1 diameter {2 * ra!r}")
            .replace("set atom 2 diameter 0.01", f"set atom 2 diameter {2 * rb!r}"))
    open(os.path.join(tmp, "unequal.liggghts"), "w").write(deck)
    v = {"c": 1e4, "epsE": 0.001, "k3": 0.01, "epsB": 0.0005, "amp": -4e-5}
    for f in os.listdir(DECKS):
        shutil.copy(os.path.join(DECKS, f), tmp)
    open(os.path.join(tmp, "unequal.liggghts"), "w").write(deck)
    cmd = [args.exe, "-in", "unequal.liggghts", "-echo", "none", "-log", "log.lammps"]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, errors="replace", env=ENV, timeout=600)
    check(p.returncode == 0, "radii 2 and 8 mm, loaded past the elastic limit: the run completes")
    rows = read_pull(os.path.join(tmp, "pull.txt"))  # overlap from D_eq = 10 mm
    m1, m2 = sphere_mass(2 * ra), sphere_mass(2 * rb)
    params = dict(pull_params(1e4, 0.001, 0.01, 0.0005), **{"--ra": ra, "--rb": rb,
                                                           "--meff": m1 * m2 / (m1 + m2)})
    law = compare_with_law(args, rows, params, "radii 2 and 8 mm")
    check(1 in [s for *_, s in law], "the unequal pair bonds")
    dmax = max(d for d, _, _ in rows)
    check(dmax > 0.001 * 0.01, f"it was loaded past its elastic limit (max overlap {dmax:.2e} m)")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--exe", required=True)
    ap.add_argument("--replay", required=True)
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    args.exe = os.path.abspath(args.exe)
    args.replay = os.path.abspath(args.replay)
    tmp = tempfile.mkdtemp(prefix=f"clay-{args.case}-")
    try:
        CASES[args.case](args, tmp)
    except Failure:
        print(f"case {args.case} FAILED; files kept in {tmp}")
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"case {args.case} passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
