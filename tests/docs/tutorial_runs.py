#!/usr/bin/python3
"""Runs docs/tutorial.md as a reader would: every block marked `<!-- file: NAME -->` is written
to NAME, every block marked `<!-- run -->` is run, in the page's order, in one shell in a
scratch folder, with CLAY set to this clone. Then checks what the page says the reader gets:
the soil fragment, the blade, a force CSV of the whole pull with a draft that the blade
pushed, the plot, the ParaView picture, a log without errors that names the contact loop.

usage: tutorial_runs.py
"""
import csv
import os
import re
import subprocess

from clay_checks import check, finish, work_dir

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PAGE = os.path.join(ROOT, "docs", "tutorial.md")


def script(page):
    """The page's marked blocks as one shell script (files as here-documents)."""
    parts = ["set -eu"]
    for marker, body in re.findall(r"<!-- (run|file: \S+) -->\n```[a-z]*\n(.*?)```", page, re.S):
        if marker == "run":
            parts.append(body)
        else:
            name = marker.split(": ", 1)[1]
            parts.append(f"cat > {name} <<'TUTORIAL_FILE_END'\n{body}TUTORIAL_FILE_END")
    return "\n".join(parts) + "\n", len(parts) - 1


def main():
    page = open(PAGE).read()
    text, blocks = script(page)
    check(blocks >= 8, f"the page has its file and run blocks ({blocks})")
    work = work_dir("tutorial")
    # python3 as on a Debian machine: the system's, with its matplotlib (not one a user put first)
    env = dict(os.environ, CLAY=ROOT, PATH="/usr/bin:" + os.environ.get("PATH", ""), OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    p = subprocess.run(["bash", "-c", text], cwd=work, env=env, capture_output=True, text=True,
                       errors="replace", timeout=1200)
    print(p.stdout[-2000:])
    check(p.returncode == 0, f"every command of the page runs (exit {p.returncode}): {p.stderr[-600:]!r}")
    d = os.path.join(work, "mywork")
    screen = open(os.path.join(d, "screen.txt"), errors="replace").read() if os.path.exists(
        os.path.join(d, "screen.txt")) else ""
    check("ERROR" not in screen and "contacts computed by LIGGGHTS-Clay's own loop" in screen
          and "bed pressed to" in screen, "the deck's log: no error, the press's result, the own contact loop")
    rows = list(csv.DictReader(open(os.path.join(d, "forces.csv")))) if os.path.exists(
        os.path.join(d, "forces.csv")) else []
    travel = float(rows[-1]["displacement_m"]) if rows else 0.0
    drafts = [float(r["draft_N"]) for r in rows]
    check(len(rows) > 100 and abs(travel - 0.05) < 0.002,
          f"forces.csv covers the 50 mm pull ({len(rows)} rows, {1000 * travel:.1f} mm)")
    check(bool(drafts) and min(drafts[len(drafts) // 2:]) > 0,
          f"the soil pushes against the blade over the second half (draft {drafts[-1] if drafts else 0:.0f} N)")
    for name in ("mysoil.liggghts", "blade.stl", "plate.stl", "draft.png", "pull.png"):
        path = os.path.join(d, name)
        check(os.path.exists(path) and os.path.getsize(path) > 0, f"{name} written")


if __name__ == "__main__":
    main()
    finish()
