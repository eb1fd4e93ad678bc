// SPDX-License-Identifier: GPL-3.0-or-later
// NLGS throughput on a dense packing: contact updates per second on one core.
// A touching periodic lattice (every grain has 2 Dim neighbours) with random
// velocities, Morton ordered by the System; its contact problem is solved with a
// fixed number of sweeps (tolerance 0) and timed. The rate counts the local solves
// actually done (SolveReport::contactUpdates): dormant contacts and quiet blocks
// (2D defaults) are not swept every sweep. Not run by ctest.
#include "nscd/nscd.hpp"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <random>

namespace {

template<int Dim> void bench(int perSide, int sweeps, double friction) {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  sys.settings().recordContactProblem = true;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, friction, 0.3);
  const double r = 0.01;
  nscd::Periodicity<Dim> box;
  box.periodic.fill(true);
  box.hi = Vec::Constant(perSide * 2.0 * r);
  sys.setPeriodicity(box);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int count = Dim == 2 ? perSide * perSide : perSide * perSide * perSide;
  for (int k = 0; k < count; ++k) {
    Vec x, v;
    int rest = k;
    for (int d = 0; d < Dim; ++d) {
      x[d] = (rest % perSide + 0.5) * 2.0 * r;
      rest /= perSide;
      v[d] = 0.1 * u(rng);
    }
    sys.addGrain(x, r, mat, v);
  }
  const auto report = sys.step(1e-3);  // builds the problem (detection, assembly)
  const nscd::ContactProblem<Dim> problem = sys.lastContactProblem();
  nscd::SolverSettings settings;
  settings.tolerance = 0.0;
  settings.maxIterations = sweeps;
  nscd::ContactProblem<Dim> work = problem;
  nscd::solveNlgs(work, settings);  // warm-up
  const int repeats = 9;  // best of several: the machine may be shared
  double best = 1e300, bestCpu = 1e300;  // wall and CPU time per local solve
  nscd::SolveReport solved;
  for (int rep = 0; rep < repeats; ++rep) {
    work = problem;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    solved = nscd::solveNlgs(work, settings);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, seconds / solved.contactUpdates);
    bestCpu = std::min(bestCpu, cpu / solved.contactUpdates);
  }
  std::printf("%dD  grains %7d  contacts %8zu  friction %.1f  %d sweeps, %.1f local solves per contact  %.3g contact"
              " updates/s wall, %.3g per CPU second  (step: detection %.3f s, assembly %.3f s)\n",
              Dim, count, problem.contacts.size(), friction, solved.iterations,
              double(solved.contactUpdates) / problem.contacts.size(), 1.0 / best, 1.0 / bestCpu,
              report.timeDetection, report.timeAssembly);
}

}  // namespace

int main() {
  std::printf("neighbour search backend: %s\n", nscd::System<3>::neighbourSearchBackend());
  bench<3>(30, 50, 0.3);
  bench<3>(30, 50, 0.0);
  bench<2>(200, 50, 0.3);
  bench<2>(200, 50, 0.0);
  return 0;
}
