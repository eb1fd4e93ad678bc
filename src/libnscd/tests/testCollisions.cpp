// SPDX-License-Identifier: GPL-3.0-or-later
// A dense, fully periodic 3D (and 2D) granular gas without walls: linear
// momentum is conserved to round-off, kinetic energy never increases (e < 1,
// friction), and every solved contact satisfies Signorini-Newton and Coulomb.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

template<int Dim> void buildGas(nscd::System<Dim>& sys, int perSide, double restitution, double friction) {
  using Vec = nscd::VecT<Dim>;
  const double rMax = 0.01, spacing = 2.1 * rMax;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, friction, restitution);
  nscd::Periodicity<Dim> box;
  box.periodic.fill(true);
  box.hi = Vec::Constant(perSide * spacing);
  sys.setPeriodicity(box);
  const int count = Dim == 2 ? perSide * perSide : perSide * perSide * perSide;
  for (int k = 0; k < count; ++k) {
    Vec x;
    int rest = k;
    for (int d = 0; d < Dim; ++d) {
      x[d] = (rest % perSide + 0.5) * spacing;
      rest /= perSide;
    }
    Vec v;
    for (int d = 0; d < Dim; ++d) v[d] = 0.5 * unit(rng);
    nscd::AngVecT<Dim> w = nscd::DimTraits<Dim>::zeroAngular();
    if constexpr (Dim == 2) w = 20.0 * unit(rng);
    else w = 20.0 * Vec(unit(rng), unit(rng), unit(rng));
    const double radius = rMax * (0.8 + 0.2 * (0.5 + 0.5 * unit(rng)));  // polydisperse
    sys.addGrain(x, radius, mat, v, w);
  }
}

template<int Dim> nscd::VecT<Dim> momentum(const nscd::System<Dim>& sys) {
  nscd::VecT<Dim> p = nscd::VecT<Dim>::Zero();
  for (int k = 0; k < sys.grains().size(); ++k) p += sys.grains().mass[k] * sys.grains().velocity[k];
  return p;
}

template<int Dim> void checkGas() {
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  sys.settings().reorderInterval = 7;
  buildGas<Dim>(sys, Dim == 2 ? 20 : 8, 0.5, 0.3);
  double massSpeed = 0.0;
  for (int k = 0; k < sys.grains().size(); ++k) massSpeed += sys.grains().mass[k] * sys.grains().velocity[k].norm();
  const nscd::VecT<Dim> p0 = momentum(sys);
  double energy = nscdtest::kineticEnergy(sys);
  const double energy0 = energy;
  int maxActive = 0;
  for (int s = 0; s < 300; ++s) {
    const auto report = sys.step(1e-3);
    ASSERT_TRUE(report.converged) << "step " << s;
    maxActive = std::max(maxActive, report.activeContacts);
    const double newEnergy = nscdtest::kineticEnergy(sys);
    // slack: solver tolerance 1e-12 on impulses, so ~1e-11 relative in energy
    ASSERT_LE(newEnergy, energy * (1.0 + 1e-10)) << "step " << s;
    energy = newEnergy;
    ASSERT_LT((momentum(sys) - p0).norm(), 1e-13 * massSpeed) << "step " << s;
  }
  EXPECT_GT(maxActive, sys.grains().size() / 20);  // a real multi-contact test
  EXPECT_LT(energy, 0.8 * energy0);                 // and a dissipative one
}

TEST(Collisions, MomentumAndEnergy3D) { checkGas<3>(); }
TEST(Collisions, MomentumAndEnergy2D) { checkGas<2>(); }

// Checks the contact law on a solved problem with an independent evaluation of
// the relative velocities.
template<int Dim> void checkContactLaw() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  sys.settings().recordContactProblem = true;
  buildGas<Dim>(sys, Dim == 2 ? 20 : 8, 0.5, 0.3);
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());  // adds sustained contacts
  int sticking = 0, sliding = 0;
  for (int s = 0; s < 60; ++s) {
    sys.step(1e-3);
    nscd::ContactProblem<Dim> p = sys.lastContactProblem();
    nscd::SolverSettings solver;
    solver.tolerance = 1e-13;
    ASSERT_TRUE(nscd::solveNlgs(p, solver).converged);
    for (const auto& c : p.contacts) {
      const Vec dv = p.velocity[c.b] - p.velocity[c.a];
      Vec u = dv;
      if constexpr (Dim == 2) {
        const Vec t = c.tangents()[0];
        u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]) * t;
      } else {
        u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]).cross(c.normal);
      }
      const double un = u.dot(c.normal);
      const Vec ut = u - un * c.normal;
      Vec pt = Vec::Zero();
      for (int d = 1; d < Dim; ++d) pt += c.impulse[d] * c.tangents()[d - 1];
      const double pn = c.impulse[0], vTol = 1e-9;
      ASSERT_GE(pn, 0.0);
      ASSERT_LE(pt.norm(), c.friction * pn * (1.0 + 1e-12));  // inside the cone
      if (pn == 0.0) continue;
      EXPECT_NEAR(un, c.targetNormalVelocity, vTol);  // Signorini-Newton, closed contact
      if (pt.norm() < c.friction * pn * (1.0 - 1e-9)) {
        ++sticking;
        EXPECT_LT(ut.norm(), vTol);
      } else if (ut.norm() > vTol) {
        ++sliding;  // impulse opposes the sliding velocity
        EXPECT_NEAR(pt.dot(ut) / (pt.norm() * ut.norm()), -1.0, 1e-9);
      }
    }
  }
  EXPECT_GT(sticking, 0);
  EXPECT_GT(sliding, 0);
}

TEST(Collisions, ContactLawAndCone3D) { checkContactLaw<3>(); }
TEST(Collisions, ContactLawAndCone2D) { checkContactLaw<2>(); }

}  // namespace

// Grains moving together (a cloud falling as a whole) are not contacts: the
// grain-grain alert follows their relative speed, not their common speed. Two
// grains approaching each other are still found within one step.
TEST(Collisions, AlertFollowsRelativeSpeed) {
  const double r = 1e-3, h = 1e-3;
  nscd::System<3> sys;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.0, 1.0);
  const Eigen::Vector3d common(0.0, 0.0, -5.0);  // 5 mm per step, 2.5 gaps
  sys.addGrain({0, 0, 0}, r, mat, common);
  sys.addGrain({3 * r, 0, 0}, r, mat, common);  // gap r, closing at 0
  sys.step(h);
  EXPECT_EQ(sys.contacts().size(), 0u);

  // the same pair closing at 2 x 0.6 m/s: gap r is closed within the step
  nscd::System<3> closing;
  closing.addMaterial(2500.0);
  closing.setContactLaw(0, 0, 0.0, 1.0);
  const int a = closing.addGrain({0, 0, 0}, r, 0, common + Eigen::Vector3d(0.6, 0, 0));
  const int b = closing.addGrain({3 * r, 0, 0}, r, 0, common - Eigen::Vector3d(0.6, 0, 0));
  closing.step(h);
  ASSERT_EQ(closing.contacts().size(), 1u);
  EXPECT_LT(closing.velocity(a).x(), 0.0);  // bounced
  EXPECT_GT(closing.velocity(b).x(), 0.0);
}
