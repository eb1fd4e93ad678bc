# SPDX-License-Identifier: GPL-3.0-or-later
"""What the tabulate*.py scripts of this benchmark share: reading the driver's and
LIGGGHTS's logs, and the machine description every results file starts with."""
import os
import platform
import re
import subprocess


def keyvalues(path, numbers=True):
    """The `key value` lines of a file as a dict ({} if the file is missing);
    values as floats where they parse (numbers=True) or as strings."""
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        parts = line.split()
        if len(parts) != 2:
            continue
        out[parts[0]] = parts[1]
        if numbers:
            try:
                out[parts[0]] = float(parts[1])
            except ValueError:
                pass
    return out


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "?"


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def git_head(project):
    return sh("git -C '%s' rev-parse --short HEAD" % project) or "?"


def machine():
    """One line: OS, CPU, cores and the load average now."""
    return "%s %s; CPU: %s; nproc %d; load average at the end: %s" % (
        platform.system(), platform.machine(), cpu_model(), os.cpu_count(), open("/proc/loadavg").read().split()[:3])


def libnscd_line(prefix, project):
    """The libnscd install a results file was made with: prefix, md5 of the library, git HEAD."""
    return "`%s` (libnscd.so md5 %s); project git HEAD %s%s" % (
        prefix, sh("md5sum '%s/lib/libnscd.so' | cut -c1-12" % prefix), git_head(project),
        " (src/libnscd has uncommitted changes)" if sh("git -C '%s' status --porcelain src/libnscd" % project) else "")


def liggghts_version():
    return sh("dpkg-query -W -f='${Package} ${Version}' liggghts")


def nscd_run(runs, name):
    """The driver's log runs/name.log, with the load averages of runs/name.load."""
    r = keyvalues(os.path.join(runs, name + ".log"))
    if r:
        r.update(keyvalues(os.path.join(runs, name + ".load")))
    return r


def liggghts_run(d, n):
    """A LIGGGHTS deposit of run's liggghts_case in directory d ({} if it did not finish)."""
    r = keyvalues(os.path.join(d, "time.txt"))
    if not r:
        return r
    r.update(keyvalues(os.path.join(d, "phi.txt")))
    geo = keyvalues(os.path.join(d, "geometry.txt"))
    r["n"] = geo.get("n", n)
    log = open(os.path.join(d, "log.liggghts")).read()
    screen = open(os.path.join(d, "stdout.txt")).read()
    r["loop_wall"] = sum(float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on", log))
    # thermo lines: step atoms ke vmax f_ts[1] f_ts[2] f_ts[3]
    thermo = [[float(x) for x in line.split()] for line in log.splitlines()
              if re.match(r"^\s+\d+\s+\d+(\s+[-+0-9.eE]+){5}\s*$", line)]
    r["steps"] = int(max(t[0] for t in thermo)) if thermo else 0
    r["rayleigh_frac"] = max((t[4] for t in thermo), default=float("nan"))
    r["hertz_frac"] = max((t[5] for t in thermo), default=float("nan"))
    r["skin_frac"] = max((t[6] for t in thermo), default=float("nan"))
    m = re.search(r"^AT_REST time ([0-9.eE+-]+) vmax ([0-9.eE+-]+)", log, re.M)
    r["t_end"], r["vmax_end"] = (float(m.group(1)), float(m.group(2))) if m else (float("nan"), float("nan"))
    r["warnings"] = len(re.findall(r"^WARNING", screen, re.M))
    r.update({"liggghts_" + k: v for k, v in keyvalues(os.path.join(d, "load.txt")).items()})
    pair = wall = 0.0
    for line in open(os.path.join(d, "overlap.txt")):
        if line.startswith("#"):
            continue
        v = [float(x) for x in line.split()[1:]]
        pair = max(pair, v[0])
        wall = max([wall] + v[1:])
    r["overlap_pair"], r["overlap_wall"] = pair, wall
    r["cpu"] = r["time_cpu_user"] + r["time_cpu_sys"]
    return r


def f(x, fmt="%.3g"):
    try:
        return fmt % x
    except TypeError:
        return "n/a"
