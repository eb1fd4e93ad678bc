// SPDX-License-Identifier: GPL-3.0-or-later
// NLGS convergence. A problem on which the sweeps cycled (the predicted-gap test
// switching two contacts on and off in turn) converges. The stopping test
// (SolverSettings) on hyperstatic packings: every step of a lattice at rest
// converges, and the lattice stays at rest to the tolerance.
// (The coupled packed bed of tests/coupling/packedBed is the case in which a
// redundant contact flickering at 1e-20 of the others' impulses held a converged
// solve at the sweep cap before the guard's exception; this dry lattice does not
// flicker, so it guards the rest of the stopping test.)
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

// A simple cubic lattice of equal touching spheres (disks in 2D) on a floor
// inside four (two) side walls that touch the outer grains: every grain has
// redundant contacts, so the static impulses are not unique.
template<int Dim> void latticeOnAPlate(nscd::System<Dim>& sys, int nx, int layers, double r) {
  using Vec = nscd::VecT<Dim>;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.4, 0.0);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  for (int d = 0; d < Dim - 1; ++d) {
    Vec n = Vec::Zero();
    n[d] = 1.0;
    sys.addPlane(Vec::Zero(), n, mat);
    sys.addPlane(2.0 * r * nx * n, -n, mat);
  }
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < (Dim == 3 ? nx : 1); ++j) {
        Vec x = Vec::Zero();
        x[0] = (2 * i + 1) * r;
        if constexpr (Dim == 3) x[1] = (2 * j + 1) * r;
        x[Dim - 1] = (2 * l + 1) * r;
        sys.addGrain(x, r, mat);
      }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
}

template<int Dim> void checkHyperstaticLattice() {
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-6;
  sys.settings().solver.maxIterations = 2000;
  const int nx = 4, layers = 6;
  const double r = 5e-5, h = 1e-2;  // the coupled packed bed's grains and step
  latticeOnAPlate<Dim>(sys, nx, layers, r);
  int worst = 0;
  for (int s = 0; s < 200; ++s) {
    const nscd::StepReport report = sys.step(h);
    ASSERT_TRUE(report.converged) << "step " << s << ": " << report.iterations << " sweeps, residual "
                                  << report.residual;
    worst = std::max(worst, report.iterations);
  }
  // at rest: the lattice carries its weight; the velocity error is set by the
  // tolerance, measured 1.2e-6 (2D) and 4.3e-7 (3D) of g h
  double speed = 0.0;
  for (const auto& v : sys.grains().velocity) speed = std::max(speed, v.norm());
  EXPECT_LT(speed, 1e-5 * nscdtest::g * h);
  std::printf("lattice %dD: at most %d sweeps per step\n", Dim, worst);
}

TEST(Convergence, HyperstaticLatticeConverges2D) { checkHyperstaticLattice<2>(); }
TEST(Convergence, HyperstaticLatticeConverges3D) { checkHyperstaticLattice<3>(); }

// Two grains between five frozen bodies, cut out of a dry deposit: one grain sits
// on a neighbour and 3.2 um above another; plain NLGS (before the lock in
// solveNlgs) switched those two contacts on and off every sweep, the residual
// stayed at 0.74 for 10^4 sweeps. Now: the solution, to 1e-10, with the law.
TEST(Convergence, CyclingContactsSettle) {
  using Acceleration = nscd::SolverSettings::Acceleration;
  const auto problem = nscd::readContactProblem<3>(NSCD_TEST_DATA_DIR "/nlgsCycle3d.txt");
  for (const Acceleration acceleration : {Acceleration::none, Acceleration::nesterov}) {
    auto p = problem;
    nscd::SolverSettings settings;
    settings.tolerance = 1e-10;
    settings.maxIterations = 20000;
    settings.acceleration = acceleration;
    const nscd::SolveReport report = nscd::solveNlgs(p, settings);
    EXPECT_TRUE(report.converged) << report.iterations << " sweeps, residual " << report.residual;
    int closed = 0;
    for (const auto& c : p.contacts) {
      const double un = (p.velocity[c.b] - p.velocity[c.a]).dot(c.normal);  // rotation adds no normal part
      ASSERT_GE(c.impulse[0], 0.0);
      EXPECT_LE(std::hypot(c.impulse[1], c.impulse[2]), c.friction * c.impulse[0] * (1.0 + 1e-12));
      if (c.impulse[0] > 0.0) {
        ++closed;
        EXPECT_NEAR(un, c.targetNormalVelocity, 1e-9);  // m/s; g h = 1e-2
      } else {
        EXPECT_GE(c.gapAtTheta + p.hTheta * un, -1e-12);  // open: no penetration at the end of the step
      }
    }
    EXPECT_EQ(closed, 3);
    std::printf("cycle problem, %s: %d sweeps\n", acceleration == Acceleration::none ? "plain" : "Nesterov",
                report.iterations);
  }
}

// A cluster of touching grains flying together at 10 m/s, their velocities apart
// by round-off (3e-15 m/s), with restitution 1: the impulses the step needs are as
// small as the rounding of the velocities they change, so the relative stopping
// test alone stays of order 1 (3D, before the round-off floor of SolverSettings:
// 10^4 sweeps, residual 1.5e-2, not converged). Converged in a few sweeps, and the
// cluster keeps its velocity.
template<int Dim> void checkRoundOffImpulses() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-8;
  sys.settings().solver.maxIterations = 10000;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 1.0);
  const double r = 1e-3;
  Vec common = Vec::Zero();
  common[0] = 10.0;
  common[1] = -7.0;
  std::srand(3);
  auto noise = [] { return 3e-15 * (2.0 * std::rand() / RAND_MAX - 1.0); };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int l = 0; l < (Dim == 3 ? 2 : 1); ++l) {
        Vec x = Vec::Zero(), v = common;
        x[0] = (2 * i + 1) * r;
        x[1] = (2 * j + 1) * r;
        if constexpr (Dim == 3) x[2] = (2 * l + 1) * r;
        for (int d = 0; d < Dim; ++d) v[d] += noise();
        sys.addGrain(x, r, mat, v);
      }
  for (int s = 0; s < 5; ++s) {
    const nscd::StepReport report = sys.step(1e-3);
    EXPECT_TRUE(report.converged) << "step " << s;
    EXPECT_LE(report.iterations, 10) << "step " << s;
  }
  for (const Vec& v : sys.grains().velocity) EXPECT_LT((v - common).norm(), 1e-13);
}

TEST(Convergence, RoundOffImpulsesConverge2D) { checkRoundOffImpulses<2>(); }
TEST(Convergence, RoundOffImpulsesConverge3D) { checkRoundOffImpulses<3>(); }
}  // namespace
