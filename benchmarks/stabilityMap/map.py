# SPDX-License-Identifier: GPL-3.0-or-later
"""The stability map of nscdPimpleFoam: sweeps over the numerical parameters a user chooses, each run
classified against a stated reference (run by benchmarks/stabilityMap/run, which sets the
environment).

Sweeps (cases built from the tutorials' templates, in runCases/<sweep>/<run>):
- resolution: one 1 mm glass bead settling in water (grain Reynolds number about 130) in a closed
  column 12 d wide and 48 d tall of cubic cells of h = 0.5 to 12 d, porosity centre and divided.
  Quantity: the terminal velocity (the mean of the last 20 steps of 0.15 s) against the closure's
  terminal velocity of an isolated grain (alpha = 1), tolerance 2 %.
- grainCourant: a dry deposit (the tutorial dryDeposit's box and beads, 3-5 mm, the cloud cut to
  its lower third: about 800 beads) at time steps from 2.5e-4 to 2e-2 s, with grain sub-steps
  (maxGrainDisplacement 0.5, up to 1000) and without (maxSubSteps 1). The grain Courant number is
  v dt / r_min with v = sqrt(2 g H) the speed of the highest bead at the floor. Quantity: the
  settled bed's centroid height at 0.8 s against the run at the smallest step with sub-steps,
  tolerance 2 %.
- outerCorrectors: the tutorial hinderedSettling's box at solid fraction 0.2 (Stokes regime) with
  1, 2, 3, 5 and 10 outer correctors (no grainCoupling). Quantity: the settling velocity in the
  zero-volume-flux frame against the closure's homogeneous prediction, tolerance 5 % (the
  validation's), over the second half of 0.5 s.
- solidFraction: the same box at solid fractions 0.01 to 0.36 (the densest nscdSetGrains' random
  addition reaches), 2 outer correctors, 1 s. Quantity: as outerCorrectors, tolerance 5 %. (A
  packed bed, the jammed end, is tutorials/packedBedErgun's validation.)
- densityRatio: one 1 mm grain in the hinderedSettling box made 64 d tall (16 x 16 x 64 d,
  periodic, cells of 2 d, smoothing 3 d) of water at grain-to-fluid density ratios 0.5 (it rises)
  to 300 (grain Reynolds numbers 66 to 2,700), for 8 times the time it takes to reach its terminal
  velocity, steps of at most a quarter cell. Quantity: the settling velocity in the
  zero-volume-flux frame against the closure's, tolerance 2 %. Why 64 d: in the 16 d cube the
  grain falls into its own wake across the period (ratio 100, Re 1,500: 5.3 % fast, 8.6 % with
  cells of 4 d; 1.6 % in the tall box).
- grainReynolds: the same box and fluid with one glass grain (density ratio 2.5) of 0.1 to 3 mm,
  grain Reynolds numbers from about 0.5 to 1,000; quantity and tolerance as densityRatio.
- swarmTimeStep: the CI-sized 2D swarm (tests/lib/swarm2DSmokeCase: 387 disks of 150 um in the
  tutorial's glycerin-like fluid, 1 outer corrector as the tutorial) for 1 s at time steps 0.005 to
  0.1 s (the tutorial's: 0.01). Quantity: the cloud's fall velocity (mean grain velocity over the
  last 0.3 s) against the run at 0.005 s, tolerance 5 %.
- viscous: the same box at solid fraction 0.1 in glycerol (mu 1.412 Pa s), time steps that give a
  viscous number nu dt / h^2 of 1 to 1000 (h the cell size; grain and fluid Courant numbers stay
  below 0.01), 1 and 2 outer correctors, 40 steps. Quantity: as outerCorrectors, tolerance 5 %
  (the settling velocity over the second half of the steps).
- viscousGraded: the same on a graded mesh, 16 layers whose halves are graded 10:1 towards the
  middle (cells 2 x 2 x 0.24 d to 2 x 2 x 2.4 d), the viscous number the guard's (h the thinnest
  layer's thickness, a cell's smallest extent) from 10 to 100.

Classes: accurate; inaccurate (off by more than the tolerance); stopped (exit code 1 with a FOAM
FATAL error: the solver named the problem); unstable (a crash (SIGFPE, SIGSEGV, abort), a NaN, a
grain lost, or a normal end with the quantity off by more than 50 %). 'warned' says whether the log
has a warning or a NOT CONVERGED / CAPPED mark that a user would see.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import time

import coupledgrains as cg
from foamfield import read_internal_field, time_dirs

# What tells a user of each sweep's problem, in the solver's log
WARN_RESOLUTION = r"grains are in cells smaller than"  # the cell-to-grain warning at start
WARN_SUBSTEPS = r"CAPPED|NOT CONVERGED"                  # sub-steps held back, contact solve unconverged
WARN_COUPLING = r"NOT CONVERGED|viscous number"         # outer loop unconverged, the viscous-number warning
HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.environ["NSCD_PROJECT_DIR"]
TUTORIALS = os.path.join(PROJECT, "tutorials")
RUNS = os.path.join(HERE, "runCases")
RHO_P, G = 2500.0, 9.81


def sh(cmd, cwd, log, timeout=3600):
    """Run a shell command in cwd with its output to log; the exit code (124 on a timeout)."""
    with open(os.path.join(cwd, log), "w") as out:
        try:
            return subprocess.run(cmd, shell=True, executable="/bin/bash", cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                                  timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            return 124


def foam_set(case, path, entry, value):
    subprocess.run(["foamDictionary", path, "-entry", entry, "-set", str(value)], cwd=case,
                   check=True, stdout=subprocess.DEVNULL)


def sub_entry(case, path, entry, value):
    """Set an entry inside a list of dictionaries (foamDictionary cannot address those): the first
    line `entry ...;` of the file."""
    full = os.path.join(case, path)
    text, n = re.subn(rf"(\n\s*{entry}\s+)[^;]+;", rf"\g<1>{value};", open(full).read(), count=1)
    if n != 1:
        sys.exit(f"no entry {entry} in {full}")
    open(full, "w").write(text)


def clone(template_dirs, dest):
    shutil.rmtree(dest, ignore_errors=True)
    os.makedirs(dest)
    for src, name in template_dirs:
        shutil.copytree(src, os.path.join(dest, name))


def grain_statistics(case):
    path = os.path.join(case, "postProcessing", "grainStatistics", "0", "grainStatistics.dat")
    rows = []
    if os.path.isfile(path):
        for line in open(path):
            if not line.startswith("#") and line.strip():
                rows.append([float(x) for x in line.split()])
    return rows


def solver_outcome(case, code, warning):
    """(crashed or stopped or None, warned, note) from the exit code and the solver's log; warned:
    the log has the sweep's warning (a regular expression)."""
    log = open(os.path.join(case, "log.nscdPimpleFoam"), errors="replace").read()
    warned = bool(re.search(warning, log))
    if code == 1 and "FOAM FATAL" in log:
        message = log[log.index("FOAM FATAL"):].split("\n")[1].strip()
        return "stopped", True, message[:110]
    if code != 0:
        signal = {136: "SIGFPE", 139: "SIGSEGV", 134: "abort", 124: "timeout"}.get(code, f"exit {code}")
        return "unstable", warned, signal
    if re.search(r"\bnan\b", log, re.I):
        return "unstable", warned, "NaN in the log"
    return None, warned, ""


def classify(case, code, value, reference, tolerance, warning, extra_bad=None):
    bad, warned, note = solver_outcome(case, code, warning)
    if bad:
        return bad, warned, note, None
    if extra_bad:
        return "unstable", warned, extra_bad, None
    error = value / reference - 1
    if abs(error) > 0.5:
        return "unstable", warned, f"off by {error:+.1%}", error
    return ("accurate" if abs(error) <= tolerance else "inaccurate"), warned, f"{error:+.2%}", error


def lost_grains(stats):
    counts = {int(r[1]) for r in stats}
    return f"grain count changed ({sorted(counts)})" if len(counts) > 1 else None


# ----------------------------------------------------------------------------------- resolution
def isolated_terminal_velocity(d, rho, mu):
    weight = cg.sphere_volume(d) * (RHO_P - rho) * G
    return cg.bisect(lambda u: cg.difelice_drag(1.0, u, d, rho, mu) - weight, 1e-9, 10.0)


def sweep_resolution():
    rows = []
    template = os.path.join(TUTORIALS, "singleGrainSettling")
    d, rho, nu = 1e-3, 998.2, 1.0038068523342016e-06
    reference = isolated_terminal_velocity(d, rho, rho * nu)
    for projection in ("centre", "divided"):
        for cells_per_d in (0.5, 1, 1.5, 2, 3, 4, 6, 12):
            h = cells_per_d * d
            case = os.path.join(RUNS, "resolution", f"{projection}_h{cells_per_d:g}d")
            clone([(os.path.join(template, "0.orig"), "0"), (os.path.join(template, "constant"), "constant"),
                   (os.path.join(template, "system"), "system")], case)
            nxy, nz = round(12 / cells_per_d), round(48 / cells_per_d)
            with open(os.path.join(case, "system", "blockMeshDict"), "w") as f:
                f.write(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object blockMeshDict; }}
scale 1e-3;
vertices ((0 0 0) (12 0 0) (12 12 0) (0 12 0) (0 0 48) (12 0 48) (12 12 48) (0 12 48));
blocks (hex (0 1 2 3 4 5 6 7) ({nxy} {nxy} {nz}) simpleGrading (1 1 1));
boundary ( walls {{ type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }} );
""")
            foam_set(case, "constant/transportProperties", "rho", rho)
            foam_set(case, "constant/transportProperties", "nu", nu)
            foam_set(case, "constant/nscdProperties", "grainsCoeffs/porosity", projection)
            foam_set(case, "constant/nscdProperties", f"grainsCoeffs/{projection}Coeffs", "{ smoothingLength 0; }")
            foam_set(case, "constant/nscdProperties", "grainsCoeffs/alphaMin", 0.2)
            foam_set(case, "constant/nscdProperties", "grainsCoeffs/onClip", "report")
            sub_entry(case, "system/nscdSetGrainsDict", "centre", "(0.0063 0.0058 0.042)")
            foam_set(case, "system/controlDict", "endTime", 0.15)
            foam_set(case, "system/controlDict", "writeInterval", 0.15)
            start = time.time()
            code = sh("blockMesh && nscdSetGrains", case, "log.setup")
            code = code or sh("nscdPimpleFoam", case, "log.nscdPimpleFoam")
            stats = grain_statistics(case)
            speed = -sum(r[9] for r in stats[-20:]) / 20 if len(stats) >= 20 else float("nan")
            outcome = classify(case, code, speed, reference, 0.02, WARN_RESOLUTION, lost_grains(stats))
            rows.append((f"{projection}, h = {cells_per_d:g} d", f"{speed:.4g} m/s", f"{reference:.4g} m/s",
                         "2 %") + outcome[:3] + (f"{time.time() - start:.0f} s",))
            print("resolution", rows[-1], flush=True)
    return rows


# ---------------------------------------------------------------------------------- grainCourant
def sweep_grain_courant():
    rows = []
    template = os.path.join(TUTORIALS, "dryDeposit")
    top, r_min = 0.08, 1.5e-3
    impact = math.sqrt(2 * G * top)
    results = {}
    for substeps in (True, False):
        for dt in (2.5e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2):
            name = f"dt{dt:g}_{'substeps' if substeps else 'single'}"
            case = os.path.join(RUNS, "grainCourant", name)
            clone([(os.path.join(template, "0.orig"), "0"), (os.path.join(template, "constant"), "constant"),
                   (os.path.join(template, "system"), "system")], case)
            sub_entry(case, "system/nscdSetGrainsDict", "max", f"(0.06 0.06 {top})")
            foam_set(case, "system/controlDict", "deltaT", dt)
            foam_set(case, "system/controlDict", "writeInterval", 0.8)
            foam_set(case, "constant/nscdProperties", "grainsCoeffs/maxGrainDisplacement", 0.5)
            foam_set(case, "constant/nscdProperties", "grainsCoeffs/maxSubSteps", 1000 if substeps else 1)
            start = time.time()
            code = sh("blockMesh && nscdSetGrains", case, "log.setup")
            code = code or sh("nscdPimpleFoam", case, "log.nscdPimpleFoam")
            stats = grain_statistics(case)
            height = stats[-1][6] if stats else float("nan")
            results[name] = (case, code, height, stats, dt, substeps, time.time() - start)
    reference = results["dt0.00025_substeps"][2]
    for name, (case, code, height, stats, dt, substeps, seconds) in results.items():
        outcome = classify(case, code, height, reference, 0.02, WARN_SUBSTEPS, lost_grains(stats))
        courant = impact * dt / r_min
        rows.append((f"dt {dt:g} s (Co_g {courant:.2g}), {'sub-steps' if substeps else 'no sub-steps'}",
                     f"{height * 1e3:.2f} mm", f"{reference * 1e3:.2f} mm", "2 %") + outcome[:3]
                    + (f"{seconds:.0f} s",))
        print("grainCourant", rows[-1], flush=True)
    return rows


# ------------------------------------------------------------------- suspensions (hinderedSettling)
def closure_settling(phi, d, rho, mu, rho_p=RHO_P):
    """The closure's homogeneous settling velocity in the zero-volume-flux frame, e w (negative for
    grains lighter than the fluid: they rise)."""
    e = 1 - phi
    weight = cg.sphere_volume(d) * abs(rho_p - rho) * G
    w = cg.bisect(lambda s: cg.difelice_drag(e, s, d, rho, mu) / e - weight, 1e-12, 100.0)
    return math.copysign(e * w, rho_p - rho)


def suspension_case(case, phi, d, rho, nu, dt, end, outer, rho_p=RHO_P, height=16, graded=False):
    template = os.path.join(TUTORIALS, "hinderedSettling", "box")
    clone([(os.path.join(template, "0.orig"), "0"), (os.path.join(template, "constant"), "constant"),
           (os.path.join(template, "system"), "system")], case)
    side = 16 * d
    foam_set(case, "system/blockMeshDict", "scale", repr(side / 32))
    if height != 16:   # a taller box of the same cells; the grains in its lowest 16 d
        z = 2 * height
        foam_set(case, "system/blockMeshDict", "vertices",
                 f"((0 0 0) (32 0 0) (32 32 0) (0 32 0) (0 0 {z}) (32 0 {z}) (32 32 {z}) (0 32 {z}))")
        foam_set(case, "system/blockMeshDict", "blocks",
                 f"(hex (0 1 2 3 4 5 6 7) (8 8 {height // 2}) simpleGrading (1 1 1))")
    if graded:   # 16 layers, each half graded 10:1 towards the middle: cells 2 x 2 x 0.24 d to 2.4 d
        foam_set(case, "system/blockMeshDict", "blocks",
                 "(hex (0 1 2 3 4 5 6 7) (8 8 16) simpleGrading (1 1 ((0.5 0.5 0.1) (0.5 0.5 10))))")
    sub_entry(case, "system/nscdSetGrainsDict", "solidFraction", phi)
    sub_entry(case, "system/nscdSetGrainsDict", "diameter", d)
    sub_entry(case, "system/nscdSetGrainsDict", "max", f"({side} {side} {side})")
    foam_set(case, "constant/transportProperties", "rho", rho)
    foam_set(case, "constant/transportProperties", "nu", repr(nu))
    foam_set(case, "constant/nscdProperties", "grainsCoeffs/materials/glass/density", rho_p)
    foam_set(case, "system/controlDict", "deltaT", repr(dt))
    foam_set(case, "system/controlDict", "endTime", repr(end))
    foam_set(case, "system/controlDict", "writeControl", "timeStep")
    foam_set(case, "system/controlDict", "writeInterval", max(1, round(end / dt / 10)))
    foam_set(case, "system/fvSolution", "PIMPLE/nOuterCorrectors", outer)
    subprocess.run(["foamDictionary", "system/fvSolution", "-entry", "PIMPLE/grainCoupling", "-remove"],
                   cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    code = sh("blockMesh && nscdSetGrains && postProcess -func writeCellVolumes -time 0", case, "log.setup")
    return code or sh("nscdPimpleFoam", case, "log.nscdPimpleFoam")


def settling_velocity(case, phi):
    """-(1 - phi)(Us - Uf) averaged over the written times of the second half."""
    times = [t for t in time_dirs(case) if float(t) > 0]
    half = [t for t in times if float(t) >= 0.5 * float(times[-1])] if times else []
    volumes = read_internal_field(os.path.join(case, "0", "V"))
    values = []
    for t in half:
        grains = cg.read_cloud(case, t)
        us = sum(u[2] for u in grains["U"]) / len(grains["U"])
        alpha = read_internal_field(os.path.join(case, t, "alpha"))
        u = read_internal_field(os.path.join(case, t, "U"))
        uf = sum(a * V * v[2] for a, V, v in zip(alpha, volumes, u)) / sum(a * V for a, V in zip(alpha, volumes))
        values.append(-(1 - phi) * (us - uf))
    return sum(values) / len(values) if values else float("nan")


def suspension_row(sweep, name, label, phi, d, rho, nu, dt, end, outer, reference, tolerance, **box):
    """Run one suspension case (suspension_case; box: rho_p, height) and classify its settling
    velocity against the reference: the sweep's table row."""
    case = os.path.join(RUNS, sweep, name)
    start = time.time()
    code = suspension_case(case, phi, d, rho, nu, dt, end, outer, **box)
    stats = grain_statistics(case) if code == 0 else []
    value = settling_velocity(case, phi) if code == 0 else float("nan")
    outcome = classify(case, code, value, reference, tolerance, WARN_COUPLING, lost_grains(stats))
    row = (label, f"{value:.4g} m/s", f"{reference:.4g} m/s", f"{100 * tolerance:g} %") + outcome[:3] \
        + (f"{time.time() - start:.0f} s",)
    print(sweep, row, flush=True)
    return row


def sweep_outer_correctors():
    phi, d, rho, nu = 0.2, 2e-4, 1261.0, 1.5860428231562253e-05
    reference = closure_settling(phi, d, rho, rho * nu)
    return [suspension_row("outerCorrectors", f"outer{outer}", f"nOuterCorrectors {outer}", phi, d, rho, nu,
                           1e-2, 0.5, outer, reference, 0.05)
            for outer in (1, 2, 3, 5, 10)]


def sweep_solid_fraction():
    d, rho, nu = 2e-4, 1261.0, 1.5860428231562253e-05
    return [suspension_row("solidFraction", f"phi{phi:g}", f"solid fraction {phi:g}", phi, d, rho, nu, 1e-2,
                           1.0, 2, closure_settling(phi, d, rho, rho * nu), 0.05)
            for phi in (0.01, 0.05, 0.1, 0.2, 0.3, 0.36)]


def single_grain_row(sweep, name, label, d, ratio):
    """One grain of diameter d and density ratio `ratio` settling in the tall periodic box of water
    (see the docstring), its settling velocity against the closure's: the sweep's table row."""
    rho, nu = 998.2, 1.0038068523342016e-06
    height = 64                                         # in d: see the docstring
    phi = cg.sphere_volume(d) / (16 * d) ** 3          # one grain in the lowest 16 d
    h = 16 * d / 8
    rho_p = ratio * rho
    reference = closure_settling(phi, d, rho, rho * nu, rho_p)
    relaxation = abs(reference) / (G * abs(1 - 1 / ratio))   # time to the terminal velocity
    end = 8 * relaxation
    dt = min(0.25 * h / abs(reference), end / 200)
    return suspension_row(sweep, name, f"{label} (Re {abs(reference) * d / nu:.3g})", phi, d, rho, nu, dt, end, 2,
                          reference, 0.02, rho_p=rho_p, height=height)


def sweep_density_ratio():
    return [single_grain_row("densityRatio", f"ratio{ratio:g}", f"rho_p/rho_f {ratio:g}", 1e-3, ratio)
            for ratio in (0.5, 1.5, 2.5, 10, 100, 300)]


def sweep_grain_reynolds():
    return [single_grain_row("grainReynolds", f"d{d * 1e3:g}mm", f"d = {d * 1e3:g} mm", d, 2.5)
            for d in (1e-4, 3e-4, 1e-3, 3e-3)]


def sweep_viscous():
    rows = []
    phi, d, rho, nu = 0.1, 2e-4, 1261.0, 1.412 / 1261.0
    h = 16 * d / 8
    reference = closure_settling(phi, d, rho, rho * nu)
    for outer in (1, 2):
        for number in (1, 3, 10, 30, 100, 300, 1000):
            dt = number * h * h / nu
            rows.append(suspension_row("viscous", f"nu{number}_outer{outer}",
                                       f"nu dt/h^2 {number}, nOuterCorrectors {outer}", phi, d, rho, nu, dt,
                                       40 * dt, outer, reference, 0.05))
    return rows


def sweep_viscous_graded():
    """The viscous sweep's suspension on a graded mesh: 16 layers of 2 x 2 d cells graded 10:1 in
    each half, the thinnest 0.24 d (aspect ratio 8). The number is the guard's, nu dt / h^2 with h
    the thinnest layer's thickness (a cell's smallest extent); by the cube root of its cells'
    volume it is 17 times smaller."""
    rows = []
    phi, d, rho, nu = 0.1, 2e-4, 1261.0, 1.412 / 1261.0
    h = 16 * d / 2 * (10 ** (1 / 7) - 1) / (10 ** (8 / 7) - 1)    # the thinnest layer
    reference = closure_settling(phi, d, rho, rho * nu)
    for outer in (1, 2):
        for number in (10, 20, 30, 40, 100):
            dt = number * h * h / nu
            rows.append(suspension_row("viscousGraded", f"nu{number}_outer{outer}",
                                       f"nu dt/h^2 {number}, nOuterCorrectors {outer}", phi, d, rho, nu, dt,
                                       40 * dt, outer, reference, 0.05, graded=True))
    return rows


def sweep_swarm_time_step():
    rows = []
    results = {}
    for dt in (0.005, 0.01, 0.02, 0.05, 0.1):
        case = os.path.join(RUNS, "swarmTimeStep", f"dt{dt:g}")
        shutil.rmtree(case, ignore_errors=True)
        os.makedirs(os.path.dirname(case), exist_ok=True)
        start = time.time()
        code = sh(f". {PROJECT}/tests/lib/testFunctions && . {PROJECT}/tests/lib/swarm2DSmokeCase"
                  f" && swarm2DSmokeCase {case}", os.path.dirname(case), f"log.setup.dt{dt:g}")
        if code == 0:
            foam_set(case, "system/controlDict", "deltaT", dt)
            foam_set(case, "system/controlDict", "endTime", 1)
            foam_set(case, "system/controlDict", "writeInterval", 1)
            code = sh("blockMesh && nscdSetGrains", case, "log.setup")
            code = code or sh("nscdPimpleFoam", case, "log.nscdPimpleFoam")
        stats = grain_statistics(case)
        # the cloud's fall velocity: the mean grain velocity over the last 0.3 s
        late = [r for r in stats if r[0] > 0.7 + 1e-9]
        value = -sum(r[8] for r in late) / len(late) if late else float("nan")
        results[dt] = (case, code, value, stats, time.time() - start)
    reference = results[0.005][2]
    for dt, (case, code, value, stats, seconds) in results.items():
        outcome = classify(case, code, value, reference, 0.05, WARN_COUPLING, lost_grains(stats))
        rows.append((f"dt {dt:g} s", f"{value * 1e3:.3f} mm/s", f"{reference * 1e3:.3f} mm/s", "5 %")
                    + outcome[:3] + (f"{seconds:.0f} s",))
        print("swarmTimeStep", rows[-1], flush=True)
    return rows


SWEEPS = {
    "resolution": ("Cell size (single grain in water, terminal velocity)", sweep_resolution),
    "grainCourant": ("Grain Courant number (dry deposit, settled height)", sweep_grain_courant),
    "outerCorrectors": ("Outer correctors (suspension at 0.2, settling velocity)", sweep_outer_correctors),
    "viscous": ("Viscous number (suspension at 0.1 in glycerol, settling velocity)", sweep_viscous),
    "viscousGraded": ("Viscous number on a graded mesh (the same suspension, cells 8:1 to 1.2:1)",
                      sweep_viscous_graded),
    "solidFraction": ("Solid fraction (suspension, settling velocity)", sweep_solid_fraction),
    "swarmTimeStep": ("Time step (2D swarm, CI size, fall velocity)", sweep_swarm_time_step),
    "densityRatio": ("Density ratio (one grain in a periodic box of water, settling velocity)",
                     sweep_density_ratio),
    "grainReynolds": ("Grain Reynolds number (one glass grain in a periodic box of water, settling velocity)",
                      sweep_grain_reynolds),
}
HEADER = "| run | measured | reference | tolerance | class | warned | note | wall time |\n|---|---|---|---|---|---|---|---|"


def read_previous(path):
    """The tables of an earlier results.md, by sweep name (kept for the sweeps not rerun)."""
    out = {}
    if not os.path.isfile(path):
        return out
    for block in open(path).read().split("\n## ")[1:]:
        name = re.search(r"`(\w+)`", block.split("\n")[0])
        if name:
            out[name.group(1)] = block
    return out


def read_tables(path):
    """Every sweep's rows of a results.md (those run now and those kept), as the sweeps write them:
    (run, measured, reference, tolerance, class, warned, note, wall time)."""
    tables = {}
    for name, block in read_previous(path).items():
        rows = []
        for line in block.split("\n"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 8 and cells[4] in ("accurate", "inaccurate", "stopped", "unstable"):
                rows.append(cells[:5] + [cells[5] == "yes"] + cells[6:])
        tables[name] = rows
    return tables


def plot(tables, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"accurate": "tab:green", "inaccurate": "tab:orange", "stopped": "tab:blue",
               "unstable": "tab:red"}
    fig, axes = plt.subplots(len(tables), 1, figsize=(10, 1.0 + 0.32 * sum(len(r) for r in tables.values())),
                             squeeze=False)
    for ax, (name, rows) in zip(axes[:, 0], tables.items()):
        ax.barh(range(len(rows)), [1] * len(rows), color=[colours[r[4]] for r in rows])
        for k, r in enumerate(rows):
            ax.text(0.01, k, f"{r[0]}: {r[4]}{' (warned)' if r[5] else ''}  {r[6]}", va="center",
                    fontsize=7)
        ax.set_yticks([])
        ax.set_xticks([])
        ax.set_title(SWEEPS[name][0], fontsize=9)
        ax.invert_yaxis()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    args = sys.argv[1:]
    suffix = ""
    if args[:1] == ["--suffix"] and len(args) >= 2:
        suffix, args = "-" + args[1], args[2:]
    global RUNS
    RUNS = os.path.join(HERE, "runCases", suffix.lstrip("-") or "current")
    chosen = args or list(SWEEPS)
    for name in chosen:
        if name not in SWEEPS:
            sys.exit(f"unknown sweep {name}; valid: {' '.join(SWEEPS)}")
    results_path = os.path.join(HERE, f"results{suffix}.md")
    previous = read_previous(results_path)
    started = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    build = os.environ.get("NSCD_MAP_PLATFORM") or os.path.join(PROJECT, "platforms")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=os.path.dirname(build.rstrip("/")),
                            capture_output=True, text=True).stdout.strip() or f"the copy {build}"
    changed = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                             cwd=os.path.dirname(build.rstrip("/")), capture_output=True, text=True).stdout.strip()
    tables = {}
    for name in chosen:
        tables[name] = SWEEPS[name][1]()
    cpu = re.search(r"model name\s*:\s*(.*)", open("/proc/cpuinfo").read()).group(1)
    with open(results_path, "w") as f:
        f.write("# Stability map\n\n")
        f.write(f"Machine: {os.cpu_count()} cores, {cpu}; last command: `benchmarks/stabilityMap/run "
                f"{' '.join(sys.argv[1:])}` (each table says when it ran, on which build). What each sweep runs, "
                "its reference and the classes: `map.py`.\n")
        for name in SWEEPS:
            if name in tables:
                f.write(f"\n## {SWEEPS[name][0]}: `{name}`\n\nRun {started}, the build of {commit}"
                        f"{' plus uncommitted changes' if changed else ''}.\n\n{HEADER}\n")
                for r in tables[name]:
                    f.write("| " + " | ".join([r[0], r[1], r[2], r[3], r[4], "yes" if r[5] else "no",
                                               r[6].replace("|", "/"), r[7]]) + " |\n")
            elif name in previous:
                f.write("\n## " + previous[name].rstrip() + "\n")
    plot(read_tables(results_path), os.path.join(HERE, f"map{suffix}.png"))
    print(open(results_path).read())


if __name__ == "__main__":
    main()
