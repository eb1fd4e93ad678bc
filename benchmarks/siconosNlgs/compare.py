# SPDX-License-Identifier: GPL-3.0-or-later
"""libnscd's solveNlgs against Siconos' fc3d NSGS on exported closed-contact subproblems.

Run by ./run with /usr/bin/python3 (python3-siconos, python3-scipy); see README.md.

    compare.py --nlgs <nlgsFc3d> --repeats N --out results.json \
               NAME:DUMP:PREFIX:TARGET[,TARGET...] [...]

For every problem (exported beforehand by `nlgsFc3d export DUMP PREFIX`) and every target
residual R*, with R(r) = Siconos' fc3d_compute_error on (W, q, mu) normalised by |q|:
  - Siconos fc3d NSGS (default options) runs with tolerance R*: its stopping test is R itself
    (light error, then full error on exit, until R < tolerance), so no tuning is needed;
  - libnscd's tolerance is tuned by bisection (in log, to 0.1 %) to the largest value whose
    solution has R <= R*;
then N rounds, each timing one libnscd solve and one Siconos solve (order alternating), from zero
impulses. Only the solve calls are timed (libnscd: solveNlgs inside nlgsFc3d serve; Siconos:
fc3d_driver). Every timed solution's R is recomputed here with the same function.
"""
import argparse
import json
import math
import statistics
import subprocess
import sys
import time
import warnings

import numpy as np
import scipy.sparse as sparse
import siconos.numerics as sn

warnings.simplefilter("ignore")  # Siconos' "performance warning" on int32 index conversion


def load(prefix):
    meta = {}
    with open(prefix + ".meta") as f:
        for line in f:
            key, value = line.split(None, 1)
            meta[key] = value.strip()
    Wi = np.fromfile(prefix + ".Wi.i32", np.int32)
    Wj = np.fromfile(prefix + ".Wj.i32", np.int32)
    Wv = np.fromfile(prefix + ".Wv.f64")
    q = np.fromfile(prefix + ".q.f64")
    mu = np.fromfile(prefix + ".mu.f64")
    ref = np.fromfile(prefix + ".ref.f64")
    n = q.size
    W = sparse.csc_matrix((Wv, (Wi, Wj)), shape=(n, n))
    W.indices = W.indices.astype(np.int64)  # Siconos' CSparse uses 64-bit indices
    W.indptr = W.indptr.astype(np.int64)
    return meta, W, q, mu, ref


class Siconos:
    """fc3d problem with W in Siconos' sparse block storage (what its NSGS is written for)."""

    def __init__(self, W, q, mu):
        self.n = q.size
        self.q, self.mu = q, mu
        csc_problem = sn.FrictionContactProblem(3, W, q, mu)  # W as NM_SPARSE (CSparse)
        info, sbm = sn.SBM_from_csparse(3, sn.NM_csc(csc_problem.M))
        assert info == 0, "SBM_from_csparse failed"
        M = sn.NM_create(sn.NM_SPARSE_BLOCK, self.n, self.n)
        M.matrix1 = sbm
        self.problem = sn.FrictionContactProblem(3, M, q, mu)
        self.keep = (csc_problem, sbm, M)
        self.norm_q = float(np.linalg.norm(q))
        self.scratch = np.zeros(self.n)

    def residual(self, r):
        """The common residual: Siconos' fc3d_compute_error (natural map of the De Saxce
        complementarity, rho = 1) divided by |q|, as Siconos' NSGS uses it."""
        info, error = sn.fc3d_compute_error(self.problem, np.ascontiguousarray(r), self.scratch, 0.0, None,
                                            self.norm_q)
        return float(error)

    def solve(self, tolerance, max_iterations=1000000):
        options = sn.SolverOptions(sn.SICONOS_FRICTION_3D_NSGS)
        options.dparam[sn.SICONOS_DPARAM_TOL] = tolerance
        options.iparam[sn.SICONOS_IPARAM_MAX_ITER] = max_iterations
        r = np.zeros(self.n)
        u = np.zeros(self.n)
        c0 = time.process_time()
        t0 = time.perf_counter()
        info = sn.fc3d_driver(self.problem, r, u, options)
        seconds = time.perf_counter() - t0
        cpu_seconds = time.process_time() - c0
        return dict(r=r, info=int(info), iterations=int(options.iparam[sn.SICONOS_IPARAM_ITER_DONE]),
                    own_residual=float(options.dparam[sn.SICONOS_DPARAM_RESIDU]), seconds=seconds,
                    cpu_seconds=cpu_seconds)

    @staticmethod
    def settings():
        options = sn.SolverOptions(sn.SICONOS_FRICTION_3D_NSGS)
        local = sn.solver_options_get_internal_solver(options, 0)
        return dict(solver=sn.solver_options_id_to_name(options.solverId),
                    local_solver=sn.solver_options_id_to_name(local.solverId),
                    error_evaluation=int(options.iparam[sn.SICONOS_FRICTION_3D_IPARAM_ERROR_EVALUATION]),
                    local_tolerance=float(local.dparam[sn.SICONOS_DPARAM_TOL]),
                    local_max_iterations=int(local.iparam[sn.SICONOS_IPARAM_MAX_ITER]))


class Nlgs:
    """libnscd's solveNlgs in a nlgsFc3d serve process (problem read once)."""

    def __init__(self, program, dump, prefix):
        self.prefix = prefix
        self.process = subprocess.Popen([program, "serve", dump, prefix], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, bufsize=1)
        ready = self.process.stdout.readline().split()
        if not ready or ready[0] != "ready":
            raise RuntimeError("nlgsFc3d serve did not start: %r" % ready)
        self.contacts = int(ready[1])

    def _ask(self, line):
        self.process.stdin.write(line + "\n")
        self.process.stdin.flush()
        reply = self.process.stdout.readline().split()
        if not reply or reply[0] != "ok":
            raise RuntimeError("nlgsFc3d serve: %r -> %r" % (line, reply))
        return dict(iterations=int(reply[1]), own_residual=float(reply[2]), converged=reply[3] == "1",
                    seconds=float(reply[4]), cpu_seconds=float(reply[5]))

    def solve(self, tolerance, max_iterations=1000000, keep=True):
        out = self.prefix + ".nlgs.f64"
        result = self._ask("solve %.17g %d %s" % (tolerance, max_iterations, out if keep else "-"))
        if keep:
            result["r"] = np.fromfile(out)
            result["u"] = np.fromfile(out + ".u")
        return result

    def solve_full(self, tolerance, max_iterations=1000000):
        return self._ask("full %.17g %d -" % (tolerance, max_iterations))

    def close(self):
        self.process.stdin.write("quit\n")
        self.process.stdin.close()
        self.process.wait()


def tune_nlgs(nlgs, siconos, target):
    """Largest libnscd tolerance (to 0.1 % in log) whose solution has R <= target."""
    cache = {}

    def ok(log_tolerance):
        if log_tolerance not in cache:
            result = nlgs.solve(10.0 ** log_tolerance)
            cache[log_tolerance] = (siconos.residual(result["r"]) <= target, result)
        return cache[log_tolerance][0]

    hi = math.log10(target) + 2.0  # start loose, then tighten by decades
    if ok(hi):
        return 10.0 ** hi, len(cache)
    lo = hi - 1.0
    while not ok(lo):
        lo -= 1.0
        if lo < math.log10(target) - 14.0:
            raise RuntimeError("libnscd never reaches R <= %g" % target)
    while hi - lo > math.log10(1.001):
        mid = 0.5 * (lo + hi)
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return 10.0 ** lo, len(cache)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--nlgs", required=True)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--out", required=True)
    parser.add_argument("problems", nargs="+", help="NAME:DUMP:PREFIX:TARGET[,TARGET...]")
    args = parser.parse_args()
    report = dict(siconos_settings=Siconos.settings(), repeats=args.repeats, problems=[])

    for spec in args.problems:
        name, dump, prefix, targets = spec.split(":")
        meta, W, q, mu, ref = load(prefix)
        siconos = Siconos(W, q, mu)
        nlgs = Nlgs(args.nlgs, dump, prefix)
        assert nlgs.contacts == q.size // 3
        entry = dict(name=name, dump=dump, meta=meta, closed_contacts=q.size // 3, nnz=int(W.nnz),
                     W_asymmetry=float(abs(W - W.T).max() / abs(W).max()),
                     reference_residual=siconos.residual(ref), runs=[])
        print("%s: %d closed contacts (of %s in the dump), W nnz %d, reference solution R = %.3e"
              % (name, q.size // 3, meta["contactsInDump"], W.nnz, entry["reference_residual"]), flush=True)
        for target in [float(t) for t in targets.split(",")]:
            t0 = time.perf_counter()
            nlgs_tolerance, trials = tune_nlgs(nlgs, siconos, target)
            # mapping check: u = W r + q against libnscd's own end-of-step velocities
            check = nlgs.solve(nlgs_tolerance)
            u_mapped = W @ check["r"] + q
            mapping_error = float(abs(u_mapped - check["u"]).max() / abs(q).max())
            print("  R* %.0e: libnscd tolerance %.6g (%d trial solves, %d sweeps); u = W r + q check %.1e"
                  % (target, nlgs_tolerance, trials, check["iterations"], mapping_error), flush=True)
            rounds = []
            for k in range(args.repeats):
                order = ("nlgs", "siconos") if k % 2 == 0 else ("siconos", "nlgs")
                row = {}
                for which in order:
                    if which == "nlgs":
                        result = nlgs.solve(nlgs_tolerance)
                    else:
                        result = siconos.solve(target)
                    result["residual"] = siconos.residual(result["r"])
                    if which == "siconos" and result["residual"] > target:
                        print("    warning: Siconos stopped at R = %.3e > R* (info %d)" % (result["residual"],
                                                                                      result["info"]))
                    del result["r"]
                    result.pop("u", None)
                    row[which] = result
                full = nlgs.solve_full(nlgs_tolerance)
                row["nlgs_full"] = full
                rounds.append(row)
                print("    round %d: libnscd %.4f s (CPU %.4f, %d sweeps, R %.3e)  Siconos %.4f s (CPU %.4f, %d"
                      " sweeps, R %.3e)" % (k + 1, row["nlgs"]["seconds"], row["nlgs"]["cpu_seconds"],
                                           row["nlgs"]["iterations"], row["nlgs"]["residual"],
                                           row["siconos"]["seconds"], row["siconos"]["cpu_seconds"],
                                           row["siconos"]["iterations"], row["siconos"]["residual"]), flush=True)
            med = lambda which, key: statistics.median(r[which][key] for r in rounds)
            run = dict(target=target, nlgs_tolerance=nlgs_tolerance, tuning_solves=trials,
                       mapping_error=mapping_error, rounds=rounds,
                       nlgs_seconds=med("nlgs", "seconds"), siconos_seconds=med("siconos", "seconds"),
                       nlgs_full_seconds=med("nlgs_full", "seconds"),
                       nlgs_cpu_seconds=med("nlgs", "cpu_seconds"), siconos_cpu_seconds=med("siconos", "cpu_seconds"),
                       nlgs_full_cpu_seconds=med("nlgs_full", "cpu_seconds"),
                       cpu_ratio_of_medians=med("siconos", "cpu_seconds") / med("nlgs", "cpu_seconds"),
                       nlgs_iterations=med("nlgs", "iterations"), siconos_iterations=med("siconos", "iterations"),
                       nlgs_full_iterations=med("nlgs_full", "iterations"),
                       nlgs_residual=max(r["nlgs"]["residual"] for r in rounds),
                       siconos_residual=max(r["siconos"]["residual"] for r in rounds),
                       ratio_of_medians=med("siconos", "seconds") / med("nlgs", "seconds"),
                       median_of_ratios=statistics.median(r["siconos"]["seconds"] / r["nlgs"]["seconds"]
                                                          for r in rounds),
                       wall_seconds=time.perf_counter() - t0)
            entry["runs"].append(run)
            print("  -> medians: libnscd %.4f s, Siconos %.4f s, ratio Siconos/libnscd %.1f (CPU time: %.1f)"
                  % (run["nlgs_seconds"], run["siconos_seconds"], run["ratio_of_medians"],
                     run["cpu_ratio_of_medians"]), flush=True)
        nlgs.close()
        report["problems"].append(entry)
        with open(args.out, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
