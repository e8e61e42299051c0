"""Reads the deck fragments of input/soils/ (written by clay-soil): the
'variable NAME equal VALUE' lines and the 'fix property/global' matrices."""
import re


def read_fragment(path):
    """Returns ({variable: value}, {property: list of rows or list of values})."""
    text = open(path).read().replace("&\n", " ")
    variables, props = {}, {}
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        m = re.match(r"variable\s+(\S+)\s+equal\s+(\S+)$", line)
        if m:
            variables[m.group(1)] = float(m.group(2))
            continue
        m = re.match(r"fix\s+\S+\s+\S+\s+property/global\s+(\S+)\s+(peratomtypepair|peratomtype|scalar)\s+(.*)$", line)
        if m:
            name, layout, rest = m.group(1), m.group(2), m.group(3).split()
            if layout == "peratomtypepair":
                n = int(rest[0])
                vals = [float(v) for v in rest[1:1 + n * n]]
                props[name] = [vals[i * n:(i + 1) * n] for i in range(n)]
            else:
                props[name] = [float(v) for v in rest]
    return variables, props


def property_line(name, matrix, new_id="cal"):
    """Lines that replace the fragment's fix for property 'name': the
    fragment's fix (clay_<name>) is removed and one with a new ID defined, so
    that the log shows which values are in effect."""
    n = len(matrix)
    rows = " &\n   ".join(" ".join(f"{v:.8g}" for v in row) for row in matrix)
    return (f"unfix clay_{name}\n"
            f"fix {new_id}_{name} all property/global {name} peratomtypepair {n} &\n   {rows}\n")
