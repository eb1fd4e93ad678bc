# SPDX-License-Identifier: GPL-3.0-or-later
"""Grain files and results of the coupled-solver tests (tests/coupling/{grainAtRest, ...}).

write_grains: the initial cloud <time>/lagrangian/<cloud>/ as nscdPimpleFoam reads it (positions in
the pre-1706 format with cell -1, so that OpenFOAM finds the cell; fields d, U, omega, material and
position at 17 significant digits) plus <time>/uniform/lagrangian/<cloud>/cloudProperties.
read_list / read_cloud: lagrangian fields written by the solver; grain_lines: the per-step log.
"""

import math
import os
import re

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)"

_BANNER = """/*--------------------------------*- C++ -*----------------------------------*\\
  nscdFoam test case (written by tests/coupling/cases/coupledCommon/coupledgrains.py)
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def _vec(v):
    return "(%r %r %r)" % tuple(float(c) for c in v)


def _write(path, cls, location, obj, body):
    with open(path, "w") as f:
        f.write(_BANNER % (cls, location, obj))
        f.write(body)
        f.write("\n// ************************************************************************* //\n")


def _field(path, cls, location, obj, values, fmt):
    body = "%d\n(\n%s\n)\n" % (len(values), "\n".join(fmt(v) for v in values))
    _write(path, cls, location, obj, body)


def write_grains(case, centres, d, U=None, omega=None, material=None, time="0", cloud="grains",
                 lengths=None):
    """The cloud at `time`. lengths: optional dict field -> number of entries to write (bad input)."""
    n = len(centres)
    U = U if U is not None else [(0.0, 0.0, 0.0)] * n
    omega = omega if omega is not None else [(0.0, 0.0, 0.0)] * n
    material = material if material is not None else [0] * n
    d = d if isinstance(d, (list, tuple)) else [d] * n
    lengths = lengths or {}
    loc = "%s/lagrangian/%s" % (time, cloud)
    dirname = os.path.join(case, loc)
    os.makedirs(dirname, exist_ok=True)
    uniform = os.path.join(case, time, "uniform", "lagrangian", cloud)
    os.makedirs(uniform, exist_ok=True)
    for stale in os.listdir(dirname):
        os.remove(os.path.join(dirname, stale))

    def cut(name, values):
        return values[: lengths.get(name, len(values))]

    _field(os.path.join(dirname, "positions"), "Cloud<passiveParticle>", loc, "positions",
           cut("positions", centres), lambda c: _vec(c) + " -1")
    _field(os.path.join(dirname, "d"), "scalarField", loc, "d", cut("d", d), lambda v: repr(float(v)))
    _field(os.path.join(dirname, "U"), "vectorField", loc, "U", cut("U", U), _vec)
    _field(os.path.join(dirname, "omega"), "vectorField", loc, "omega", cut("omega", omega), _vec)
    _field(os.path.join(dirname, "material"), "labelField", loc, "material", cut("material", material),
           lambda v: "%d" % v)
    _field(os.path.join(dirname, "position"), "vectorField", loc, "position",
           cut("position", centres), _vec)
    _write(os.path.join(uniform, "cloudProperties"), "dictionary",
           "%s/uniform/lagrangian/%s" % (time, cloud), "cloudProperties",
           "geometry        positions;\n")


def _strip(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def read_list(path):
    """A lagrangian field (scalar, label or vector list): list of floats or of 3-tuples."""
    text = _strip(open(path).read())
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*\(", text)
    if not m:
        m2 = re.search(r"(\d+)\s*\{\s*(.*?)\s*\}", text, flags=re.S)  # uniform list N{value}
        if not m2:
            raise ValueError(path + ": cannot parse list")
        value = m2.group(2)
        n = int(m2.group(1))
        if value.startswith("("):
            return [tuple(float(c) for c in re.findall(NUMBER, value))] * n
        return [float(value)] * n
    n = int(m.group(1))
    body = text[m.end():]
    if body.lstrip().startswith("("):
        triples = re.findall(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)" % (NUMBER, NUMBER, NUMBER), body)
        values = [tuple(float(c) for c in t) for t in triples[:n]]
    else:
        values = [float(v) for v in re.findall(NUMBER, body.split(")", 1)[0])[:n]]
    if len(values) != n:
        raise ValueError("%s: expected %d values, read %d" % (path, n, len(values)))
    return values


def read_cloud(case, time, cloud="grains"):
    """dict of the written lagrangian fields present (position, U, Ffluid, d, omega, material)."""
    dirname = os.path.join(case, str(time), "lagrangian", cloud)
    out = {}
    for name in ("position", "U", "Ffluid", "d", "omega", "material"):
        path = os.path.join(dirname, name)
        if os.path.isfile(path):
            out[name] = read_list(path)
    return out


def read_positions_cells(case, time, cloud="grains"):
    """The `positions` file written by OpenFOAM: list of (point, cell)."""
    path = os.path.join(case, str(time), "lagrangian", cloud, "positions")
    text = _strip(open(path).read())
    rows = re.findall(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)\s+(-?\d+)" % (NUMBER, NUMBER, NUMBER), text)
    return [((float(a), float(b), float(c)), int(k)) for a, b, c, k in rows]


_LINE = re.compile(r"^grains (\d+), contacts (\d+) \((\d+) active\).*$", re.M)


def grain_lines(log_path):
    """Per-step log lines as dicts: count, contacts, active, residual, interpenetration, minAlpha,
    clipped, clippedVolume (solid volume over the alphaMin limit, m^3), volumeError, dragImbalance
    (None in dry mode), outerChange (None with one outer corrector), converged (the contact solve),
    outerConverged (the outer loop: False when its change is marked NOT CONVERGED), line."""
    out = []
    for m in _LINE.finditer(open(log_path).read()):
        line = m.group(0)

        def grab(pattern):
            g = re.search(pattern, line)
            return float(g.group(1)) if g else None

        out.append({
            "count": int(m.group(1)),
            "contacts": int(m.group(2)),
            "active": int(m.group(3)),
            "residual": grab(r"residual (%s)" % NUMBER),
            "converged": re.search(r"residual \S+ NOT CONVERGED", line) is None,
            "outerConverged": re.search(r"outer change \S+ NOT CONVERGED", line) is None,
            "interpenetration": grab(r"max interpenetration (%s)" % NUMBER),
            "minAlpha": grab(r"min alpha (%s)" % NUMBER),
            "clipped": int(grab(r"clipped (\d+) cells")),
            "clippedVolume": grab(r"clipped \d+ cells \(raw min (?:%s), (%s) m\^3\)" % (NUMBER, NUMBER)) or 0.0,
            "volumeError": grab(r"solid volume error (%s)" % NUMBER),
            "dragImbalance": grab(r"drag imbalance (%s)" % NUMBER),
            "outerChange": grab(r"outer change (%s)" % NUMBER),
            "line": line,
        })
    return out


def step_times(log_path):
    return [float(t) for t in re.findall(r"^Time = (%s)\s*$" % NUMBER, open(log_path).read(), re.M)]


from foamfield import time_dirs  # noqa: E402,F401  (the tests use it from here)


def sphere_volume(d):
    return math.pi * d ** 3 / 6


def disk_volume(d, depth):
    return math.pi * d * d / 4 * depth


# --- closure (doc/reference.md sections 1-2), for independent checks ---
def difelice_drag(alpha, slip, d, rho, mu, chi=3.8):
    """|D| of doc/reference.md section 2: alpha^(2 - chi) Cd(Re) (pi d^2/4) (rho/2) |w|^2, Dallavalle
    Cd = (0.63 + 4.8/sqrt(Re))^2, Re = rho d alpha |w|/mu, w the interstitial slip [N]."""
    if slip == 0:
        return 0.0
    Re = rho * d * alpha * slip / mu
    Cd = (0.63 + 4.8 / math.sqrt(Re)) ** 2
    return alpha ** (2 - chi) * Cd * (math.pi * d * d / 4) * (rho / 2) * slip * slip


def difelice_beta(alpha, slip, d, rho, mu, chi=3.8):
    """The implicit drag coefficient |D|/|w| [N s/m] (its limit as slip -> 0)."""
    if slip == 0:
        return alpha ** (2 - chi) * 4.8 ** 2 / 8 * math.pi * d * mu / alpha
    return difelice_drag(alpha, slip, d, rho, mu, chi) / slip


def bisect(f, lo, hi, n=200):
    """Root of f in [lo, hi] (f(lo), f(hi) of opposite signs)."""
    flo = f(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def random_grains(n, lo, hi, d, seed, gap=0.0, dim=3, z2d=None, periodic=(False, False, False),
                  max_attempts=100000):
    """n non-overlapping grains of diameter d (list, or one value) with centres drawn uniformly in
    the box [lo + r, hi - r] (along a periodic axis in [lo, hi), distances by minimum image),
    by random sequential addition with a fixed seed; surfaces at least `gap` apart. 2D: centres
    at z = z2d."""
    import random
    rng = random.Random(seed)
    ds = d if isinstance(d, (list, tuple)) else [d] * n
    span = [hi[k] - lo[k] for k in range(dim)]

    def dist(a, b):
        s = 0.0
        for k in range(dim):
            x = a[k] - b[k]
            if periodic[k]:
                x -= span[k] * round(x / span[k])
            s += x * x
        return math.sqrt(s)

    placed = []
    for di in ds:
        r = di / 2
        for _ in range(max_attempts):
            c = [rng.uniform(lo[k], hi[k]) if periodic[k] else rng.uniform(lo[k] + r, hi[k] - r)
                 for k in range(dim)]
            if dim == 2:
                c.append(z2d)
            if all(dist(c, p) >= r + q / 2 + gap for p, q in placed):
                placed.append((tuple(c), di))
                break
        else:
            raise RuntimeError("random_grains: no place for grain %d" % len(placed))
    return [p for p, _ in placed], [q for _, q in placed]


def transport(case):
    """(rho, mu = rho nu) of the case's constant/transportProperties, as the solver reads them."""
    text = _strip(open(os.path.join(case, "constant", "transportProperties")).read())
    rho = float(re.search(r"^\s*rho\s+(?:\[[^\]]*\]\s*)?(%s)\s*;" % NUMBER, text, re.M).group(1))
    nu = float(re.search(r"^\s*nu\s+(?:\[[^\]]*\]\s*)?(%s)\s*;" % NUMBER, text, re.M).group(1))
    return rho, rho * nu
