// SPDX-License-Identifier: GPL-3.0-or-later
// Why one NLGS contact update costs more in a large problem than in a small one
// (issue 3, 6a). Reads two dumped contact problems (deposit --dump) of the same
// deposit, a small and a large one, and times a fixed number of plain NLGS sweeps
// (no stopping test, so every variant does the same work) on:
//   small              the small problem;
//   replicated         the small problem copied side by side (disjoint bodies) up to
//                      the large one's number of contacts: the large memory footprint
//                      with the small problem's data repeated;
//   distinct_K         K consecutive slices of the large problem, each as many contacts
//                      as the small one, repeated up to the large size: the same memory
//                      footprint, K small problems' worth of distinct data;
//   large              the large problem;
//   large_grouped      the large problem with, in each run of 2048 contacts, those that
//                      carry a warm-start normal impulse moved first (physically).
// Prints "key value" lines: ns per contact update (CPU time, median of the repeats).
//
//   updateCost --dim 2 --small FILE --large FILE [--sweeps 100]
#include "nscd/ContactProblem.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

template<int Dim> using Problem = nscd::ContactProblem<Dim>;

// copies of p side by side, each with its own bodies
template<int Dim> Problem<Dim> replicate(const Problem<Dim>& p, int copies) {
  Problem<Dim> q = p;
  q.velocity.clear();
  q.angularVelocity.clear();
  q.invMass.clear();
  q.invInertia.clear();
  q.contacts.clear();
  const int nBodies = static_cast<int>(p.velocity.size());
  for (int copy = 0; copy < copies; ++copy) {
    q.velocity.insert(q.velocity.end(), p.velocity.begin(), p.velocity.end());
    q.angularVelocity.insert(q.angularVelocity.end(), p.angularVelocity.begin(), p.angularVelocity.end());
    q.invMass.insert(q.invMass.end(), p.invMass.begin(), p.invMass.end());
    q.invInertia.insert(q.invInertia.end(), p.invInertia.begin(), p.invInertia.end());
    for (auto c : p.contacts) {
      c.a += copy * nBodies;
      c.b += copy * nBodies;
      q.contacts.push_back(c);
    }
  }
  return q;
}

// contacts [first, first + count) of p with the bodies they touch, in their order
template<int Dim> Problem<Dim> slice(const Problem<Dim>& p, std::size_t first, std::size_t count) {
  Problem<Dim> q = p;
  q.contacts.assign(p.contacts.begin() + first, p.contacts.begin() + first + count);
  std::vector<int> renumbered(p.velocity.size(), -1);
  for (const auto& c : q.contacts) renumbered[c.a] = renumbered[c.b] = 0;
  q.velocity.clear();
  q.angularVelocity.clear();
  q.invMass.clear();
  q.invInertia.clear();
  for (std::size_t k = 0; k < renumbered.size(); ++k) {
    if (renumbered[k] < 0) continue;
    renumbered[k] = static_cast<int>(q.velocity.size());
    q.velocity.push_back(p.velocity[k]);
    q.angularVelocity.push_back(p.angularVelocity[k]);
    q.invMass.push_back(p.invMass[k]);
    q.invInertia.push_back(p.invInertia[k]);
  }
  for (auto& c : q.contacts) {
    c.a = renumbered[c.a];
    c.b = renumbered[c.b];
  }
  return q;
}

template<int Dim> Problem<Dim> warmContactsFirst(const Problem<Dim>& p, std::size_t run) {
  Problem<Dim> q = p;
  for (std::size_t first = 0; first < q.contacts.size(); first += run) {
    const auto end = q.contacts.begin() + std::min(q.contacts.size(), first + run);
    std::stable_partition(q.contacts.begin() + first, end, [](const auto& c) { return c.impulse[0] > 0.0; });
  }
  return q;
}

template<int Dim> double nsPerUpdate(const Problem<Dim>& p, int sweeps) {
  const int repeats = p.contacts.size() < 20000 ? 21 : 3;
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    Problem<Dim> q = p;
    nscd::SolverSettings settings;
    settings.acceleration = nscd::SolverSettings::Acceleration::none;
    settings.tolerance = 0.0;  // never converged: exactly `sweeps` sweeps
    settings.maxIterations = sweeps;
    const double start = cpuSeconds();
    nscd::solveNlgs(q, settings);
    seconds.push_back(cpuSeconds() - start);
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2] / (double(sweeps) * double(p.contacts.size())) * 1e9;
}

template<int Dim> int run(const std::string& smallPath, const std::string& largePath, int sweeps) {
  const Problem<Dim> small = nscd::readContactProblem<Dim>(smallPath);
  const Problem<Dim> large = nscd::readContactProblem<Dim>(largePath);
  const std::size_t m = small.contacts.size();
  const int copies = static_cast<int>(large.contacts.size() / m);
  if (m == 0 || copies < 2) throw std::runtime_error("the large problem needs at least twice the small one's contacts");
  std::printf("small_contacts %zu\nlarge_contacts %zu\ncopies %d\nsweeps %d\n", m, large.contacts.size(), copies,
              sweeps);
  std::printf("small_ns %.2f\n", nsPerUpdate(small, sweeps));
  std::printf("replicated_ns %.2f\n", nsPerUpdate(replicate(small, copies), sweeps));
  for (int distinct = 1; distinct < copies; distinct *= 4)
    std::printf("distinct_%d_ns %.2f\n", distinct,
                nsPerUpdate(replicate(slice(large, 0, distinct * m), copies / distinct), sweeps));
  std::printf("large_ns %.2f\n", nsPerUpdate(large, sweeps));
  std::printf("large_grouped_ns %.2f\n", nsPerUpdate(warmContactsFirst(large, 2048), sweeps));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int dim = 0, sweeps = 100;
  std::string smallPath, largePath;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + a);
      return argv[++i];
    };
    if (a == "--dim") dim = std::stoi(next());
    else if (a == "--small") smallPath = next();
    else if (a == "--large") largePath = next();
    else if (a == "--sweeps") sweeps = std::stoi(next());
    else {
      std::fprintf(stderr, "usage: updateCost --dim 2|3 --small FILE --large FILE [--sweeps 100]\n");
      return 2;
    }
  }
  try {
    if (smallPath.empty() || largePath.empty() || sweeps < 1 || (dim != 2 && dim != 3))
      throw std::runtime_error("need --dim 2|3, --small FILE, --large FILE and --sweeps >= 1");
    return dim == 2 ? run<2>(smallPath, largePath, sweeps) : run<3>(smallPath, largePath, sweeps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "updateCost: %s\n", e.what());
    return 1;
  }
}
