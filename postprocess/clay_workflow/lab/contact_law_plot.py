"""Draws docs/contact-law-cycle.png: normal force against overlap for a load,
unload, pull-apart and re-contact cycle, from the pure law (clay-law-replay)
and from the same cycle run through LIGGGHTS (tests/engine/decks/pull_apart.liggghts).

usage: postprocess/plot_contact_law.py [build-dir]
"""
import os
import shutil
import subprocess
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..io.cli import Parser, refuse, run_main
from ..io.liggghts import ENV
from ..io.paths import ROOT

TOOL = "plot_contact_law.py"
DECKS = os.path.join(ROOT, "tests", "engine", "decks")

# E 5 MPa, c 10 kPa, k3 0.01, elastic limit 0.1 %, breakage limit 0.05 %, R 5 mm
VARS = {"c": 1e4, "epsE": 0.001, "k3": 0.01, "epsB": 0.0005, "amp": -4e-5, "steps": 25000}
LAW = ["--youngs", "5e6", "--poisson", "0.3", "--friction", "0.5", "--damping", "0",
       "--cohesion", "1e4", "--elastic-limit", "0.001", "--k3", "0.01",
       "--breakage-limit", "0.0005", "--ra", "0.005", "--rb", "0.005",
       "--meff", str(2000 * 3.141592653589793 * 0.01 ** 3 / 6 / 2)]


def main(argv=None):
    ap = Parser(prog=TOOL, description=__doc__.split("\n")[0])
    ap.add_argument("build", nargs="?", default=os.path.join(ROOT, "build"),
                    help="the build folder with liggghts-clay and clay-law-replay (default: build/)")

    def body(argv):
        build = os.path.abspath(ap.parse_args(argv).build)
        for exe in ("liggghts-clay", "clay-law-replay"):
            if not os.path.isfile(os.path.join(build, exe)):
                refuse(TOOL, "build", build, f"holds no {exe} (build first: scripts/build.sh)")
        draw(build)
        return 0
    return run_main(TOOL, body, argv)


def draw(build):
    tmp = tempfile.mkdtemp()
    for f in os.listdir(DECKS):
        shutil.copy(os.path.join(DECKS, f), tmp)
    cmd = [os.path.join(build, "liggghts-clay"), "-in", "pull_apart.liggghts", "-log", "none",
           "-echo", "none"]
    for k, v in VARS.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=tmp, check=True, capture_output=True, env=ENV)
    rows = []
    for line in open(os.path.join(tmp, "pull.txt"), encoding="utf-8"):
        x1, x2, vx2, fx1 = (float(w) for w in line.split())
        rows.append((0.01 - (x2 - x1), -vx2, -fx1))
    text = "".join(f"{d!r} {r!r}\n" for d, r, _ in rows)
    law = subprocess.run([os.path.join(build, "clay-law-replay")] + LAW, input=text,
                         capture_output=True, text=True, check=True).stdout.split("\n")
    f_law = [float(l.split()[0]) for l in law if l]
    shutil.rmtree(tmp)

    d_um = [r[0] * 1e6 for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(d_um, f_law, "-", color="tab:blue", lw=2, label="pure law (clay-law-replay)")
    ax.plot(d_um[::250], [r[2] for r in rows][::250], "o", ms=4, mfc="none", color="tab:red",
            label="LIGGGHTS, model clay (every 250th step)")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("overlap δ (µm)")
    ax.set_ylabel("normal force F_n (N), > 0 repulsive")
    ax.set_title("Load past the elastic limit, unload, pull apart, re-contact\n"
                 "R = 5 mm, E = 5 MPa, ε_e = 0.1 %, c = 10 kPa, ε_b = 0.05 %")
    ax.annotate("plastic loading (k_p - k_c)", (12, 0.62), fontsize=8)
    ax.annotate("elastic unloading (k_n),\nattraction k_c δ_max held", (22, 0.07), fontsize=8)
    ax.annotate("bond in tension (k_c δ_max kept), breaks at δ_b", (-39, -0.1), fontsize=8)
    ax.annotate("separated: no force; re-contact starts a fresh\ncontact on the virgin line (bonds again past δ_b)",
                (-39, 0.2), fontsize=8)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = os.path.join(ROOT, "docs", "contact-law-cycle.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)
