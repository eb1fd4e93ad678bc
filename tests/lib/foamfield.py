# SPDX-License-Identifier: GPL-3.0-or-later
"""Minimal readers for OpenFOAM ASCII files, for the test and validation scripts (no numpy)."""

import os
import re

_number = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def read_internal_field(path, n_cells=None):
    """Cell values of a volScalarField / volVectorField file: a list of floats or of tuples.

    A uniform field is expanded to n_cells values (n_cells must then be given).
    """
    text = _strip_comments(open(path).read())
    match = re.search(r"internalField\s+(uniform|nonuniform)\s+", text)
    if not match:
        raise ValueError(f"{path}: no internalField")
    rest = text[match.end():]
    if match.group(1) == "uniform":
        value = _parse_value(rest.split(";", 1)[0])
        if n_cells is None:
            raise ValueError(f"{path}: uniform internalField, give n_cells")
        return [value] * n_cells
    body = re.match(r"List<\w+>\s*(\d+)\s*\(", rest)
    if not body:
        raise ValueError(f"{path}: cannot parse nonuniform internalField")
    count = int(body.group(1))
    values_text = rest[body.end():]
    if values_text.lstrip().startswith("("):  # vectors
        triples = re.findall(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)" % (_number, _number, _number), values_text)
        values = [tuple(float(c) for c in t) for t in triples[:count]]
    else:
        numbers = re.findall(_number, values_text.split(")", 1)[0])
        values = [float(v) for v in numbers[:count]]
    if len(values) != count:
        raise ValueError(f"{path}: expected {count} values, read {len(values)}")
    return values


def _parse_value(text):
    text = text.strip()
    if text.startswith("("):
        return tuple(float(v) for v in re.findall(_number, text))
    return float(text)


def read_cell_centres(case_dir, time="0"):
    """Cell centres written by `postProcess -func writeCellCentres` (field C)."""
    return read_internal_field(f"{case_dir}/{time}/C")


def magnitude(value):
    if isinstance(value, tuple):
        return sum(c * c for c in value) ** 0.5
    return abs(value)


def max_relative_difference(a, b):
    """max |a - b| over the field, divided by max |a|."""
    if len(a) != len(b):
        raise ValueError(f"fields differ in size: {len(a)} and {len(b)}")
    scale = max(magnitude(v) for v in a) or 1.0
    diff = 0.0
    for x, y in zip(a, b):
        d = tuple(p - q for p, q in zip(x, y)) if isinstance(x, tuple) else x - y
        diff = max(diff, magnitude(d))
    return diff / scale


def read_log_values(log_path, pattern):
    """All float values captured by the first group of `pattern` in a solver log."""
    return [float(m) for m in re.findall(pattern, open(log_path).read())]


def read_lagrangian_field(path):
    """Values of a lagrangian IOField (e.g. <time>/lagrangian/grains/U): a list of floats or tuples.

    Reads the list forms OpenFOAM writes: N(...), N{value} (all equal) and the multi-line form.
    """
    text = _strip_comments(open(path).read())
    text = text[text.index("}") + 1:] if "FoamFile" in text else text
    match = re.search(r"(\d+)\s*([({])", text)
    if not match:
        raise ValueError(f"{path}: no list")
    count = int(match.group(1))
    rest = text[match.end():]
    if match.group(2) == "{":
        return [_parse_value(rest.split("}", 1)[0])] * count
    if rest.lstrip().startswith("("):  # vectors
        triples = re.findall(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)" % (_number, _number, _number), rest)
        values = [tuple(float(c) for c in t) for t in triples[:count]]
    else:
        values = [float(v) for v in re.findall(_number, rest.split(")", 1)[0])[:count]]
    if len(values) != count:
        raise ValueError(f"{path}: expected {count} values, read {len(values)}")
    return values


def read_patch_scalars(path, patch, entry="value"):
    """A scalar entry (value, gradient, ...) of one patch of a field file, as a list of floats."""
    text = _strip_comments(open(path).read())
    block = re.search(r"\b%s\s*\{([^}]*)\}" % re.escape(patch), text.split("boundaryField", 1)[1])
    if not block:
        raise ValueError(f"{path}: no patch {patch}")
    match = re.search(r"\b%s\s+(uniform\s+(%s)|nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\))"
                      % (entry, _number), block.group(1))
    if not match:
        raise ValueError(f"{path}: patch {patch} has no scalar entry {entry}")
    if match.group(2) is not None:
        return [float(match.group(2))]
    values = [float(v) for v in re.findall(_number, match.group(4))]
    if len(values) != int(match.group(3)):
        raise ValueError(f"{path}: patch {patch}: expected {match.group(3)} values in {entry}")
    return values


def mesh_bounds(case_dir):
    """(lower corner, upper corner, number of cells) of case_dir/constant/polyMesh (ASCII)."""
    mesh = os.path.join(case_dir, "constant", "polyMesh")
    text = open(os.path.join(mesh, "points")).read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    points = [tuple(float(c) for c in p)
              for p in re.findall(r"\(([^()\s]+)\s+([^()\s]+)\s+([^()\s]+)\)", text)]
    lower = tuple(min(p[i] for p in points) for i in range(3))
    upper = tuple(max(p[i] for p in points) for i in range(3))
    owner = open(os.path.join(mesh, "owner")).read()
    return lower, upper, int(re.search(r"nCells:\s*(\d+)", owner).group(1))


def time_dirs(case_dir):
    """The case's time directory names, in time order."""
    out = []
    for name in os.listdir(case_dir):
        try:
            out.append((float(name), name))
        except ValueError:
            pass
    return [name for _, name in sorted(out)]
