// SPDX-License-Identifier: GPL-3.0-or-later
// Deposits spheres under gravity into an open box of five planes with libnscd until the
// packing is nearly at rest, then takes one more recorded step and dumps its frictional
// contact problem (writeLastContactProblem, libnscd's plain-text hex-float format).
//
//   makePacking <nx> <nz> <out.dump> [seed]
//
// nx x nx x nz grains, radii uniform in [0.8, 1.2] r0 (r0 = 5 mm, density 2500 kg/m^3),
// start on a jittered lattice of spacing 2.6 r0 (jitter 0.05 r0) above the floor with small random
// velocities, box width nx * 2.6 r0. Friction 0.4, restitution 0 everywhere (grains and
// walls). h = 2 ms, theta = 1/2. During deposition the NLGS tolerance is loose (1e-4, at
// most 200 sweeps): only the final configuration matters. Stops when the largest grain speed
// stays below 2 g h for 10 consecutive steps (a grain at rest on the pile has a free velocity of
// g h) or after 2000 steps, whichever comes first.
#include "nscd/nscd.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s <nx> <nz> <out.dump> [seed]\n", argv[0]);
    return 2;
  }
  const int nx = std::atoi(argv[1]), nz = std::atoi(argv[2]);
  const std::string out = argv[3];
  const unsigned seed = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 1u;
  using Vec = Eigen::Vector3d;
  const double r0 = 0.005, spacing = 2.6 * r0, width = nx * spacing, h = 2e-3, g = 9.81;

  nscd::StepSettings settings;
  settings.solver.tolerance = 1e-4;
  settings.solver.maxIterations = 200;
  nscd::System<3> sys(settings);
  const int glass = sys.addMaterial(2500.0);
  sys.setContactLaw(glass, glass, 0.4, 0.0);
  sys.addPlane({0, 0, 0}, {0, 0, 1}, glass);
  sys.addPlane({0, 0, 0}, {1, 0, 0}, glass);
  sys.addPlane({width, 0, 0}, {-1, 0, 0}, glass);
  sys.addPlane({0, 0, 0}, {0, 1, 0}, glass);
  sys.addPlane({0, width, 0}, {0, -1, 0}, glass);
  sys.setGravity({0, 0, -g});

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = r0 * (1.0 + 0.2 * uniform(rng));
        const Vec x((i + 0.5) * spacing + 0.05 * r0 * uniform(rng), (j + 0.5) * spacing + 0.05 * r0 * uniform(rng),
                    (k + 0.5) * spacing + 0.05 * r0 * uniform(rng));
        const Vec v(0.05 * uniform(rng), 0.05 * uniform(rng), 0.05 * uniform(rng));
        sys.addGrain(x, r, glass, v);
      }

  const auto t0 = std::chrono::steady_clock::now();
  int quiet = 0, steps = 0;
  double maxSpeed = 0.0;
  nscd::StepReport report;
  for (steps = 1; steps <= 2000; ++steps) {
    report = sys.step(h);
    maxSpeed = 0.0;
    for (int id = 0; id < sys.numGrains(); ++id) maxSpeed = std::max(maxSpeed, sys.velocity(id).norm());
    quiet = maxSpeed < 2.0 * g * h ? quiet + 1 : 0;
    if (steps % 250 == 0)
      std::printf("  step %5d  contacts %7d  sweeps %4d  max speed %.3e m/s\n", steps, report.contacts,
                  report.iterations, maxSpeed);
    if (quiet >= 10) break;
  }
  sys.settings().recordContactProblem = true;
  report = sys.step(h);
  sys.writeLastContactProblem(out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("packing %s: %d grains, %d steps (%.1f s), max speed %.3e m/s, %d contacts (%d active)\n",
              out.c_str(), sys.numGrains(), steps, seconds, maxSpeed, report.contacts, report.activeContacts);
  return 0;
}
