"""Every link in the repository's Markdown resolves, and nothing in the
repository points outside it.

- Markdown links [text](target) in README.md, docs/ and bench/: a relative
  target must be a file or folder of the repository (an #anchor is stripped;
  http(s) and mailto links are not followed: the machines have no internet).
- Paths written out (docs/tillage.md, input/tillage/pull.liggghts, ...) in the
  Markdown, in deck comments and in Python/shell/C++ comments must exist too
  (a file the reader is sent to that is not there is a broken link as well).
- No tracked file points outside the repository: neither at the folder beside
  it that the developers' machines share, nor at a tracker's ticket number.
- docs/contact-model.md's list of headers to copy into a LIGGGHTS source tree names every
  header of src/ that the two model headers include.

Run from anywhere: /usr/bin/python3 tests/docs/check_docs.py
"""
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
# repository paths as a reader meets them in prose and comments
PATH = re.compile(r"(?<![\w./-])((?:docs|input|postprocess|bench|meshes|scripts|src|tests)"
                  r"/[\w./-]*\w)")
# assembled from parts so that this file, which is checked too, does not match itself
OUTSIDE = re.compile(r"\.\./" + "sha" + "red" + r"|\b" + "iss" + r"ue\s*#?\d+", re.IGNORECASE)
# a path written with a placeholder (<state>, DIR, *) names a family, not a file
PLACEHOLDER = re.compile(r"[<>*]|\b[A-Z]{2,}\b")
# folders that a tool writes when it is run (the text says which): named
# before they exist
WRITTEN = {
    "input/soils/calibrated": "postprocess/calibrate_states.py --publish",
}


def tracked():
    out = subprocess.run(["git", "-C", ROOT, "ls-files"], capture_output=True, text=True,
                         check=True).stdout
    return [f for f in out.splitlines() if os.path.isfile(os.path.join(ROOT, f))]


def text_of(path):
    try:
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            return f.read()
    except UnicodeDecodeError:
        return None


def exists(target):
    target = target.rstrip(".,;:")
    return os.path.exists(os.path.join(ROOT, target))


def check(files):
    problems = []
    for f in files:
        text = text_of(f)
        if text is None:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            where = f"{f}:{n}"
            if OUTSIDE.search(line):
                problems.append(f"{where}: points outside the repository: {line.strip()}")
            if f.endswith(".md"):
                for target in LINK.findall(line):
                    if re.match(r"(https?|mailto):", target):
                        continue
                    path = target.split("#")[0]
                    if not path:
                        continue
                    full = os.path.normpath(os.path.join(os.path.dirname(f), path))
                    if not os.path.exists(os.path.join(ROOT, full)):
                        problems.append(f"{where}: link to a missing file: {target}")
            if f.endswith((".md", ".liggghts", ".py", ".sh", ".h", ".cpp", ".txt")):
                for path in PATH.findall(line):
                    if PLACEHOLDER.search(path) or "/build" in path:
                        continue
                    if any(path == w or path.startswith(w + "/") for w in WRITTEN):
                        continue
                    if not exists(path):
                        problems.append(f"{where}: names a path that does not exist: {path}")
    return problems


def source_tree_headers():
    """Every header of src/ that the two model headers include, directly or through each other:
    what docs/contact-model.md's "Compiling the model into a LIGGGHTS source tree" must list."""
    folders = [os.path.join(ROOT, "src", d) for d in ("law", "liggghts")]
    todo, seen = ["normal_model_clay.h", "tangential_model_clay.h"], set()
    while todo:
        name = todo.pop()
        path = next((os.path.join(f, name) for f in folders if os.path.exists(os.path.join(f, name))), None)
        if path is None or name in seen:
            continue
        seen.add(name)
        todo += re.findall(r'#include "([^"]+)"', open(path).read())
    return seen


def check_source_tree_list():
    text = open(os.path.join(ROOT, "docs", "contact-model.md")).read()
    section = text.split("## Compiling the model into a LIGGGHTS source tree", 1)[-1]
    return [f"docs/contact-model.md: the source-tree header list leaves out {h}"
            for h in sorted(source_tree_headers()) if h not in section]


def main():
    problems = check(tracked()) + check_source_tree_list()
    for p in problems:
        print(p)
    if problems:
        sys.exit(f"{len(problems)} broken references")
    print("every link and path resolves; nothing points outside the repository")


if __name__ == "__main__":
    main()
