"""Tier 1 (unit): the workflow package's rooms import only the rooms below them
(study -> tillage -> lab -> io), and no two modules import each other in a circle, also
through imports inside functions. Reads the sources; imports nothing of the package."""
import ast
import os
import sys

from clay_checks import check, finish
from clay_workflow.io.paths import PACKAGE

ORDER = ("io", "lab", "tillage", "study")


def imports_of(path, module):
    """The package modules `module` (e.g. 'study.report') imports, at any depth of the file."""
    room = module.split(".")[0]
    found = set()
    for node in ast.walk(ast.parse(open(path).read())):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = [] if node.level == 2 else [room]
            target = base + (node.module.split(".") if node.module else [])
            if node.module is None or len(target) == 1:  # from . import x / from ..room import x
                found.update(".".join(target + [a.name]) for a in node.names)
            else:
                found.add(".".join(target))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("clay_workflow."):
            found.add(node.module[len("clay_workflow."):])
    return found


modules = {}
for room in ORDER:
    for name in sorted(os.listdir(os.path.join(PACKAGE, room))):
        if name.endswith(".py") and name != "__init__.py":
            modules[f"{room}.{name[:-3]}"] = os.path.join(PACKAGE, room, name)
check(len(modules) > 20, f"the package's modules are found ({len(modules)})")
check(not [n for n in os.listdir(PACKAGE) if n.endswith(".py") and n != "__init__.py"],
      "no module lies beside the rooms")

graph = {m: imports_of(p, m) for m, p in modules.items()}
for m, deps in graph.items():
    unknown = deps - set(modules)
    check(not unknown, f"{m} imports only modules of the package that exist ({sorted(unknown)})")
    below = [d for d in deps if ORDER.index(d.split(".")[0]) > ORDER.index(m.split(".")[0])]
    check(not below, f"{m} imports no room above its own ({below})")


def cycle_from(start):
    stack, seen = [(start, [start])], set()
    while stack:
        node, path = stack.pop()
        for d in graph.get(node, ()):
            if d == start:
                return path + [d]
            if d not in seen:
                seen.add(d)
                stack.append((d, path + [d]))
    return None


for m in modules:
    c = cycle_from(m)
    check(c is None, f"{m} is in no import circle ({' -> '.join(c) if c else ''})")
sys.exit(finish())
