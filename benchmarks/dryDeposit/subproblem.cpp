// SPDX-License-Identifier: GPL-3.0-or-later
//
// Is a wide bed's contact problem hard because of its width, or is every region of
// it hard? Solves a dumped problem (deposit --dump) whole, then in windows: the
// bodies [i0, i0 + M) (a compact region, since grains are in spatial order) are
// movable and every other body is prescribed at a tighter solution of the whole
// problem, so each window is the region with the right boundary velocities. If the
// windows cost as much per contact as the whole problem, the whole problem's cost
// is local; if much less, it is the coupling across the width.
//
//   subproblem --dim 2|3 --problem FILE --bodies M --windows K [--tol 1e-4] [--block B]
//
// Prints key value lines: the whole problem's sweeps and local solves per contact,
// then per window and their median, min and max.
#include "nscd/ContactProblem.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Options {
  int dim = 0, bodies = 0, windows = 0, block = -1;
  double tol = 1e-4;
  std::string problem;
};

template<int Dim> int run(const Options& o) {
  nscd::SolverSettings settings;
  settings.tolerance = o.tol;
  settings.maxIterations = 5000;
  settings.nesterovBlockContacts = o.block;
  const auto original = nscd::readContactProblem<Dim>(o.problem);
  const double nContacts = double(original.contacts.size());
  auto whole = original;
  const auto report = nscd::solveNlgs(whole, settings);
  std::printf("contacts %zu\nwhole_sweeps %d\nwhole_updates_per_contact %.1f\n", original.contacts.size(),
              report.iterations, report.contactUpdates / nContacts);
  // the boundary velocities: a solution 100x tighter than the windows' tolerance
  nscd::SolverSettings tight = settings;
  tight.tolerance = 0.01 * o.tol;
  tight.maxIterations = 20000;
  auto reference = original;
  const auto referenceReport = nscd::solveNlgs(reference, tight);
  std::printf("reference_sweeps %d\nreference_residual %.3e\n", referenceReport.iterations, referenceReport.residual);

  const int nBodies = int(original.velocity.size());
  int nGrains = 0;  // grains come first, walls (fixed bodies) after them
  for (int k = 0; k < nBodies; ++k)
    if (original.invMass[k] > 0.0) nGrains = k + 1;
  if (o.bodies <= 0 || o.bodies > nGrains) throw std::runtime_error("--bodies must be in [1, grains]");
  std::vector<double> perContact;
  for (int w = 0; w < o.windows; ++w) {
    const int first = int((long(nGrains - o.bodies) * w) / std::max(1, o.windows - 1));
    auto inside = [&](int k) { return k >= first && k < first + o.bodies; };
    nscd::ContactProblem<Dim> window = original;
    window.contacts.clear();
    for (int k = 0; k < nBodies; ++k) {
      if (inside(k)) continue;
      window.velocity[k] = reference.velocity[k];
      window.angularVelocity[k] = reference.angularVelocity[k];
      window.invMass[k] = window.invInertia[k] = 0.0;
    }
    for (const auto& c : original.contacts)
      if (inside(c.a) || inside(c.b)) window.contacts.push_back(c);
    const double n = double(window.contacts.size());
    const auto r = nscd::solveNlgs(window, settings);
    perContact.push_back(r.contactUpdates / n);
    std::printf("window %d first_body %d contacts %.0f sweeps %d updates_per_contact %.1f converged %d\n", w, first,
                n, r.iterations, perContact.back(), int(r.converged));
  }
  if (!perContact.empty()) {
    std::sort(perContact.begin(), perContact.end());
    std::printf("windows_updates_per_contact_median %.1f\nwindows_min %.1f\nwindows_max %.1f\n",
                perContact[perContact.size() / 2], perContact.front(), perContact.back());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--dim") o.dim = std::stoi(next());
      else if (a == "--problem") o.problem = next();
      else if (a == "--bodies") o.bodies = std::stoi(next());
      else if (a == "--windows") o.windows = std::stoi(next());
      else if (a == "--tol") o.tol = std::stod(next());
      else if (a == "--block") o.block = std::stoi(next());
      else throw std::runtime_error("unknown option " + a);
    }
    if (o.problem.empty()) throw std::runtime_error("--problem FILE is required");
    if (o.dim == 2) return run<2>(o);
    if (o.dim == 3) return run<3>(o);
    throw std::runtime_error("--dim must be 2 or 3");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subproblem: %s\n", e.what());
    return 1;
  }
}
