#!/usr/bin/python3
"""Tier 3: a tiny soil bin (scale 0.3, about 1,300 particles) and
short chisel pulls (36 mm at 0.1 m/s, a test-only speed). Checks the CSV
and the metrics for physical sense (draft positive, rising with depth, with
cohesion and with the bin's compaction), the compaction stage itself (a bin
of the runner's default, calibrated fragment pressed to its compaction stress,
one of an uncalibrated fragment to the bound), and that a case killed after a
checkpoint resumes, when the runner is started again, to a CSV equal to the
uninterrupted run's.

usage: tillage_small.py path/to/liggghts-clay
"""
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUNNER = os.path.join(ROOT, "postprocess", "tillage_runner.py")
from clay_workflow.io.deck_io import fix_prefix, property_line, read_bin_info, read_fragment
from clay_workflow.study.runner import merge_parts
import clay_checks
from clay_checks import check
from clay_workflow.io.liggghts import ENV
COMMON = ["--cases", "chisel:hard-dry", "--scale", "0.3", "--travel", "0.12", "--speed", "0.1",
          "--dx-checkpoint", "0.04", "--dx-dump", "0.04", "--jobs", "1", "--no-report"]


def drafts(path, start):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["draft_N"]) for r in rows if float(r["displacement_m"]) >= start]


def pull(exe, bin_dir, out, extra):
    os.makedirs(out, exist_ok=True)
    cmd = [exe, "-in", "input/tillage/pull.liggghts", "-echo", "none", "-log", os.path.join(out, "log.lammps"),
           "-var", "bin", bin_dir, "-var", "tool", "chisel", "-var", "out", out, "-var", "travel", "0.036",
           "-var", "speed", "0.1", "-var", "dxDump", "0", "-var", "dxCheckpoint", "0",
           "-var", "dxOut", "0.0006"] + extra
    subprocess.run(cmd, cwd=ROOT, env=ENV, check=True, stdout=subprocess.DEVNULL)
    (part,) = [f for f in os.listdir(out) if f.startswith("forces_from")]  # one segment
    d = drafts(os.path.join(out, part), 0.018)
    return sum(d) / len(d)


def timing_lines(log):
    """t_c and dt from model clay's time-step line, the weight from the
    density-scaling line of one LIGGGHTS log (the last of each)."""
    tc = re.findall(r"t_c = (\S+) s; timestep (\S+) s", log)
    w = re.findall(r"density scaling: factor \S+, gravity \S+ m/s\^2, weight (\S+) N", log)
    return {"tc": float(tc[-1][0]), "dt": float(tc[-1][1]), "weight": float(w[-1])} if tc and w else {}


def mass_scaled_pull(exe, bin_dir, out, factor, extra=()):
    """A pull with densities x factor in two segments (a checkpoint at 18 mm
    and a resume from it); the parts merged to out/forces.csv. Returns the
    timing lines of both segments."""
    os.makedirs(out, exist_ok=True)
    cmd = [exe, "-in", "input/tillage/pull.liggghts", "-echo", "none", "-var", "bin", bin_dir,
           "-var", "tool", "chisel", "-var", "out", out, "-var", "travel", "0.036", "-var", "speed", "0.1",
           "-var", "dxDump", "0", "-var", "dxCheckpoint", "0.018", "-var", "dxOut", "0.0006"] + list(extra)
    subprocess.run(cmd + ["-log", os.path.join(out, "log1.lammps"), "-var", "massScale", str(factor)],
                   cwd=ROOT, env=ENV, check=True, stdout=subprocess.DEVNULL)
    (ck,) = [f for f in os.listdir(out) if f.startswith("checkpoint.")]
    # the resumed segment must keep the first segment's factor whatever it is given
    subprocess.run(cmd + ["-log", os.path.join(out, "log2.lammps"), "-var", "massScale", "1",
                          "-var", "resume", "1", "-var", "checkpoint", os.path.join(out, ck)],
                   cwd=ROOT, env=ENV, check=True, stdout=subprocess.DEVNULL)
    merge_parts(out)
    return [timing_lines(open(os.path.join(out, f"log{i}.lammps")).read()) for i in (1, 2)]


def main():
    exe = os.path.abspath(sys.argv[1])
    COMMON.extend(["--exe", exe])  # the runner runs the executable the test was given
    work = tempfile.mkdtemp(prefix="clay-tillage-")
    a = os.path.join(work, "a")
    subprocess.run([sys.executable, RUNNER, "--out", a] + COMMON, check=True, env=ENV)
    case = os.path.join(a, "cases", "chisel-hard-dry")
    with open(os.path.join(case, "forces.csv")) as f:
        header = f.readline().strip()
    check(header == "step,time_s,displacement_m,draft_N,vertical_N,lateral_N", "CSV header names columns and units")
    s = json.load(open(os.path.join(case, "summary.json")))
    check(s["draft_mean_N"] > 0, f"mean draft in the steady window is positive ({s['draft_mean_N']:.3g} N)")
    check(s["work_J"] > 0, f"work done is positive ({s['work_J']:.3g} J)")
    # a bin this small moves as a block under the tool (the tool's path and the
    # far field alike by about 5 mm), so it may have no particle past the
    # disturbance threshold; the metric itself is checked on a known furrow
    # (postprocess.pure_functions, DisturbedSection)
    check(math.isfinite(s["disturbed_area_m2"]) and s["disturbed_area_m2"] >= 0
          and math.isfinite(s["path_displacement_m"]),
          f"the disturbed cross-section is computed ({s['disturbed_area_m2'] * 1e4:.3g} cm^2, "
          f"threshold {s['disturbed_threshold_m'] * 1000:.1f} mm; tool's path "
          f"{s['path_displacement_m'] * 1000:.1f} mm, far field {s['background_displacement_m'] * 1000:.1f} mm)")
    check(s["analytical"]["mckyes_ali_N"] > 0, "the McKyes-Ali draft is computed")
    for png in ("forces.png", "loosening.png"):
        check(os.path.exists(os.path.join(case, png)), f"{png} is drawn")
    # every segment's timing and neighbour statistics, read off its log before the next one's
    # replaces it: one row per segment, the pulls' steps adding up to the travel's
    with open(os.path.join(case, "segments.csv")) as f:
        rows = list(csv.DictReader(f))
    walls = open(os.path.join(case, "wall_s.txt")).read().split("\n")[:-1]
    start = open(os.path.join(case, "pull_start.liggghts")).read()
    pull_steps = round(0.036 / 0.1 / float(start.split("pullDt equal")[1].split()[0]))
    check(len(rows) == len(walls) >= 2 and sum(int(r["steps"]) for r in rows) == pull_steps
          and all(float(r["pair_s"]) > 0 and int(r["neighbors"]) > 0 for r in rows),
          f"segments.csv has a row per segment ({len(rows)} rows, {len(walls)} segments), "
          f"steps {sum(int(r['steps']) for r in rows)} of the pull's {pull_steps}")

    # physical sense: draft rises with depth and with cohesion (same bin)
    bin_dir = os.path.join(a, "bins", "hard-dry-s0.3")
    deep = pull(exe, bin_dir, os.path.join(work, "deep"), [])
    # a quarter of the working depth: in a bin this small (about 1,300 spheres of 4-10 mm, the
    # tool 54 mm deep) half and full depth are within the pull's noise (476 and 435 N on the
    # calibrated hard-dry bin), a quarter is well apart (134 N)
    shallow = pull(exe, bin_dir, os.path.join(work, "shallow"), ["-var", "depth", str(0.25 * 0.18 * 0.3)])
    nocoh = os.path.join(work, "nocohesion.liggghts")
    # the runner's default soil: the calibrated hard-dry fragment (input/soils/calibrated/)
    soil = os.path.join(ROOT, "input", "soils", "calibrated", "hard-dry.liggghts")
    check(s.get("soil_fragment") == os.path.relpath(soil, ROOT) and s.get("soil_calibration") == "calibrated",
          f"the runner's default fragment is the calibrated one ({s.get('soil_fragment')}: {s.get('soil_calibration')})")
    # no soil-soil cohesion, the tool's adhesion kept
    cohesion = read_fragment(soil)[1]["clayCohesion"]
    for i in (0, 1):
        for j in (0, 1):
            cohesion[i][j] = 0.0
    open(nocoh, "w").write(property_line("clayCohesion", cohesion, fix_prefix(soil), "test"))
    loose = pull(exe, bin_dir, os.path.join(work, "nocoh"), ["-var", "params", nocoh])
    # the one preparation: a bin of a calibrated fragment is pressed to the state's
    # compaction stress that the fragment carries (its UCS specimen reached the state's
    # density at it): the press stops at 0.97 of its force, then holds it; then
    # demoulded and cut back to its footprint
    info = read_bin_info(bin_dir)
    variables = read_fragment(soil)[0]
    sigma, gamma = variables["clayCompactionStressUpper"], 1000 * variables["clayDryDensityUpper"]
    check(0.97 <= info["binCompactionUpper"] / sigma < 1.01,
          f"the bin was compacted at {info['binCompactionUpper'] / 1e3:.1f} kPa, "
          f"0.97-1 of the fragment's compaction stress {sigma / 1e3:.1f} kPa")
    # the stress carries the specimen's density to the bin: pressed to it with the fitted
    # parameters the bin is within 10 % of its state (1382.7 against 1400 kg/m^3 here; a
    # specimen prepared with other parameters than the bin's put a scale-0.5 bin at +11 %)
    check(abs(info["binPressedDensityUpper"] / gamma - 1) < 0.10,
          f"its dry density under the platen then, {info['binPressedDensityUpper']:.1f} kg/m^3, is within "
          f"10 % of the state's {gamma:.0f} kg/m^3")
    check(info.get("binDemoulded") == 1 and info.get("binTrimmed", 0) > 0,
          f"the bin was demoulded and {info.get('binTrimmed', 0):g} spheres beyond its footprint cut away")
    pack = open(os.path.join(bin_dir, "packing.txt")).read().split()
    porosity = float(pack[pack.index("porosity") + 1])
    p = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "packing.py"),
                        os.path.join(bin_dir, "packing.txt.dump"), "--json"], capture_output=True, text=True)
    coordination = json.loads(p.stdout)["coordination_all"] if p.returncode == 0 else float("nan")
    check(0.2 < porosity < 0.6 and 2 < coordination < 12,
          f"packing.txt: porosity {porosity:.3f}; packing.py: mean coordination {coordination:.2f}")
    # a bin of an uncalibrated fragment (input/soils/, no compaction stress) is pressed to
    # the bound, compactionFactor x q_u: here 1 q_u, well below the calibrated state's 5.3
    # q_u, so it is looser and weaker
    light_soil = os.path.join(ROOT, "input", "soils", "hard-dry.liggghts")
    qu = 1000 * read_fragment(light_soil)[0]["clayUcsUpperKPa"]
    loose_bin = os.path.join(work, "bin-1qu")
    os.makedirs(loose_bin)
    subprocess.run([exe, "-in", "input/soilbin/soilbin.liggghts", "-echo", "none",
                    "-log", os.path.join(loose_bin, "log.lammps"), "-var", "soil", light_soil,
                    "-var", "scale", "0.3", "-var", "out", loose_bin, "-var", "compactionFactor", "1"],
                   cwd=ROOT, env=ENV, check=True, stdout=subprocess.DEVNULL)
    linfo = read_bin_info(loose_bin)
    check(0.97 <= linfo["binCompactionUpper"] / qu < 1.01,
          f"the uncalibrated fragment's bin was compacted at {linfo['binCompactionUpper'] / 1e3:.1f} kPa, "
          f"0.97-1 of the bound 1 q_u = {qu / 1e3:.1f} kPa")
    check(info["soilSurface"] < linfo["soilSurface"] - 0.001,
          f"more compaction lowers the surface: {linfo['soilSurface'] * 1000:.1f} mm at 1 q_u, "
          f"{info['soilSurface'] * 1000:.1f} mm at {sigma / qu:.1f} q_u")
    settled = pull(exe, loose_bin, os.path.join(work, "settled"), [])
    check(deep > 2 * settled, f"draft rises with compaction: {settled:.3g} N at 1 q_u, {deep:.3g} N at the "
          "calibrated state's compaction stress")
    check(deep > 1.5 * shallow, f"draft rises with depth: {shallow:.3g} N at a quarter of the depth, {deep:.3g} N at full depth")
    check(deep > loose, f"draft rises with cohesion: {loose:.3g} N without, {deep:.3g} N with cohesion")

    # the bed's bottom layer held in place (anchorFloor 1, the floor-anchored experiment): the
    # pull is deterministic (the same draft to the newton on the same bin), so a draft unchanged
    # would be a deck that did not anchor; an anchorFloor of 2 stops the deck with its name
    anchored = pull(exe, bin_dir, os.path.join(work, "anchored"), ["-var", "anchorFloor", "1"])
    log = open(os.path.join(work, "anchored", "log.lammps")).read()
    held = re.findall(r"(\d+) atoms in group anchored", log)
    check(held and 0 < int(held[-1]) < 0.5 * read_bin_info(bin_dir)["binParticles"]
          and abs(anchored / deep - 1) > 1e-6,
          f"anchored: {held[-1] if held else 'no'} spheres of the bottom layer held, the draft "
          f"{anchored:.6g} N against {deep:.6g} N on the free bed")
    # resumed from its checkpoint, the pull holds the same spheres (the checkpoint keeps the group)
    two = os.path.join(work, "anchored2")
    mass_scaled_pull(exe, bin_dir, two, 1, ["-var", "anchorFloor", "1"])
    again = drafts(os.path.join(two, "forces.csv"), 0.018)
    check(abs(sum(again) / len(again) / anchored - 1) < 0.05,
          f"an anchored pull resumed from its checkpoint: {sum(again) / len(again):.6g} N against "
          f"{anchored:.6g} N in one segment")
    bad = os.path.join(work, "anchor2")
    os.makedirs(bad)
    p = subprocess.run([exe, "-in", "input/tillage/pull.liggghts", "-echo", "none", "-log", "none",
                        "-var", "bin", bin_dir, "-var", "out", bad, "-var", "anchorFloor", "2"],
                       cwd=ROOT, env=ENV, capture_output=True)
    # bytes, decoded leniently: after its ERROR line LIGGGHTS prints a "special message" that
    # can hold bytes that are not UTF-8
    said = p.stdout.decode("utf-8", errors="replace")
    check(p.returncode != 0 and "anchorFloor = 2 (-) must be 0" in said,
          f"anchorFloor 2 is refused by name (exit {p.returncode}): {said.strip()[-160:]}")

    # density scaling (input/common/mass_scale.liggghts): densities x 4,
    # gravity / 4: the weight is the same, t_c and dt double, dt stays t_c/15
    # after a resume (the checkpoint holds the scaled densities), and at this
    # quasi-static pull the draft stays within the spread of a coarse run
    scaled = os.path.join(work, "scaled")
    logs = mass_scaled_pull(exe, bin_dir, scaled, 4)
    base = timing_lines(open(os.path.join(work, "deep", "log.lammps")).read())
    weights = [lg.get("weight", float("nan")) for lg in logs]
    check(len(logs) == 2 and all(abs(w / base["weight"] - 1) < 1e-9 for w in weights),
          f"density scaling keeps the weight ({base['weight']:.6g} N): "
          + ", ".join(f"{w:.6g}" for w in weights) + " N")
    check(all(abs(lg["tc"] / base["tc"] - 2) < 1e-4 and abs(lg["tc"] / lg["dt"] - 15) < 1e-3 for lg in logs),
          "densities x 4 double t_c, dt = t_c/15 in both segments: "
          + ", ".join(f"t_c {lg['tc']:.4g} s dt {lg['dt']:.4g} s" for lg in logs)
          + f" (unscaled t_c {base['tc']:.4g} s)")
    d = drafts(os.path.join(scaled, "forces.csv"), 0.018)
    check(abs(sum(d) / len(d) / deep - 1) < 0.15,
          f"the draft with densities x 4 is within 15 % of the unscaled: {sum(d) / len(d):.4g} N against {deep:.4g} N")

    # kill after the first checkpoint, start the runner again: same CSV
    b = os.path.join(work, "b")
    os.makedirs(b)
    os.symlink(os.path.join(a, "bins"), os.path.join(b, "bins"))
    caseb = os.path.join(b, "cases", "chisel-hard-dry")
    p = subprocess.Popen([sys.executable, RUNNER, "--out", b] + COMMON, env=ENV, start_new_session=True,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    killed = False
    for _ in range(6000):
        time.sleep(0.1)
        ck = [f for f in os.listdir(caseb) if f.startswith("checkpoint.")] if os.path.isdir(caseb) else []
        if ck:
            time.sleep(2.0)  # let it go on past the checkpoint, then kill it
            os.killpg(p.pid, signal.SIGKILL)
            killed = True
            break
        if p.poll() is not None:
            break
    p.wait()
    check(killed and not os.path.exists(os.path.join(caseb, "done")), "the case was killed after a checkpoint")
    # OUT/STOP pauses the runner before the next segment, without running anything
    open(os.path.join(b, "STOP"), "w").close()
    paused = subprocess.run([sys.executable, RUNNER, "--out", b] + COMMON, env=ENV,
                            stdout=subprocess.PIPE, text=True)
    check(paused.returncode == 3 and "STOP exists" in paused.stdout
          and not os.path.exists(os.path.join(caseb, "done")),
          f"with OUT/STOP the runner stops before the next segment (exit {paused.returncode})")
    os.remove(os.path.join(b, "STOP"))
    second = subprocess.run([sys.executable, RUNNER, "--out", b] + COMMON, check=True, env=ENV,
                            stdout=subprocess.PIPE, text=True).stdout
    ref = open(os.path.join(case, "forces.csv")).read()
    got = open(os.path.join(caseb, "forces.csv")).read()
    check("from the checkpoint" in second, "the second start resumed from the checkpoint")
    check(got == ref, f"the resumed CSV equals the uninterrupted one ({len(got.splitlines())} vs "
          f"{len(ref.splitlines())} lines)")
    if clay_checks.failures:
        print("kept", work)
        return 1
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
