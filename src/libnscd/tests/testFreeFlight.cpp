// SPDX-License-Identifier: GPL-3.0-or-later
// Free flight under constant force: with theta = 1/2 the Moreau-Jean update is
// the exact parabola (doc/reference.md section 5), so only round-off may differ.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

namespace {

template<int Dim> void checkFreeFlight() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  const int mat = sys.addMaterial(2500.0);
  Vec x0 = Vec::Constant(0.3), v0 = Vec::LinSpaced(1.0, 2.0);
  const int id = sys.addGrain(x0, 0.01, mat, v0);
  const Vec gravity = -nscdtest::g * nscdtest::up<Dim>();
  sys.setGravity(gravity);
  const Vec force = Vec::Constant(1e-3);
  nscd::AngVecT<Dim> torque = nscd::DimTraits<Dim>::zeroAngular();
  if constexpr (Dim == 2) torque = 2e-7; else torque = Eigen::Vector3d(1e-7, -2e-7, 3e-7);
  sys.setExternalForce(id, force, torque);
  const double m = sys.mass(id), inertia = sys.grains().inertia[0];
  const Vec a = gravity + force / m;
  const double h = 1e-3;
  const int steps = 1000;
  for (int s = 0; s < steps; ++s) {
    const auto report = sys.step(h);
    ASSERT_EQ(report.contacts, 0);
  }
  const double t = steps * h;
  const Vec xExact = x0 + v0 * t + 0.5 * a * t * t;
  const Vec vExact = v0 + a * t;
  // round-off of 1000 additions of O(1) numbers: a few 1e-13 absolute
  EXPECT_LT((sys.position(id) - xExact).norm(), 1e-12 * (1.0 + xExact.norm()));
  EXPECT_LT((sys.velocity(id) - vExact).norm(), 1e-12 * (1.0 + vExact.norm()));
  if constexpr (Dim == 2)
    EXPECT_NEAR(sys.angularVelocity(id), torque / inertia * t, 1e-12 * std::abs(torque / inertia * t));
  else
    EXPECT_LT((sys.angularVelocity(id) - torque / inertia * t).norm(), 1e-12 * (torque / inertia * t).norm());
}

TEST(FreeFlight, ExactParabola2D) { checkFreeFlight<2>(); }
TEST(FreeFlight, ExactParabola3D) { checkFreeFlight<3>(); }

TEST(FreeFlight, MassConventions) {
  nscd::System<2> disks;
  const int m2 = disks.addMaterial(2000.0);
  const int d = disks.addGrain({0, 0}, 0.1, m2);
  EXPECT_NEAR(disks.mass(d), 2000.0 * M_PI * 0.01, 1e-12);                            // per unit depth
  EXPECT_NEAR(disks.grains().inertia[0], 0.5 * disks.mass(d) * 0.01, 1e-14);
  nscd::System<3> spheres;
  const int m3 = spheres.addMaterial(2000.0);
  const int s = spheres.addGrain({0, 0, 0}, 0.1, m3);
  EXPECT_NEAR(spheres.mass(s), 2000.0 * 4.0 / 3.0 * M_PI * 1e-3, 1e-12);
  EXPECT_NEAR(spheres.grains().inertia[0], 0.4 * spheres.mass(s) * 0.01, 1e-14);
}

}  // namespace
