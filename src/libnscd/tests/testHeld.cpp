// SPDX-License-Identifier: GPL-3.0-or-later
// heldGrains: a grain is held when a chain of pressed contacts links it to
// a wall or a fixed grain. A tower on a plane is held from bottom to top; a
// pair of touching grains in free fall, and a grain merely near the plane
// (no impulse), are not; a grain resting on a fixed grain is. A contact whose
// impulse is below the solver's precision (tolerance x the largest) presses
// nothing.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

namespace {

template<int Dim> void checkHeld() {
  using Vec = nscd::VecT<Dim>;
  const double r = 0.01, h = 1e-3;
  const Vec up = nscdtest::up<Dim>();
  Vec side = Vec::Zero();
  side[0] = 1.0;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 0.0);
  sys.addPlane(Vec::Zero(), up, mat);
  sys.setGravity(-nscdtest::g * up);

  // a tower of three grains on the plane
  std::vector<int> tower;
  for (int k = 0; k < 3; ++k) tower.push_back(sys.addGrain((r + 2.0 * r * k) * up, r, mat));
  // two grains high above, falling together a hair apart: a contact without impulse
  const int pairLow = sys.addGrain(10.0 * r * side + 20.0 * r * up, r, mat);
  const int pairHigh = sys.addGrain(10.0 * r * side + 22.0001 * r * up, r, mat);
  // a grain resting on a fixed grain, far from everything else
  const int anchor = sys.addGrain(30.0 * r * side + 20.0 * r * up, r, mat, Vec::Zero(),
                                  nscd::DimTraits<Dim>::zeroAngular(), true);
  const int onAnchor = sys.addGrain(30.0 * r * side + 22.0 * r * up, r, mat);
  // a grain a fraction of a radius above the plane: within the alert, not touching
  const int hovering = sys.addGrain(-10.0 * r * side + 1.02 * r * up, r, mat);

  const auto report = sys.step(h);
  ASSERT_TRUE(report.converged);
  const std::vector<char> held = sys.heldGrains();
  // tower 3, grain on the fixed one 1, and the open pair and the hovering grain
  ASSERT_EQ(report.contacts, 6);
  ASSERT_EQ(held.size(), std::size_t(sys.numGrains()));
  for (int id : tower) EXPECT_TRUE(held[id]) << "tower grain " << id;
  EXPECT_FALSE(held[pairLow]);
  EXPECT_FALSE(held[pairHigh]);
  EXPECT_TRUE(held[anchor]);
  EXPECT_TRUE(held[onAnchor]);
  EXPECT_FALSE(held[hovering]);
}

// A grain falling beside a side wall, pushed against it by a horizontal force
// eps times its weight, next to a tower on the floor: the wall contact carries
// eps m g h, the tower's bottom contact 3 m g h. Held only if eps m g h exceeds
// tolerance x 3 m g h.
template<int Dim> bool heldAgainstWall(double eps) {
  using Vec = nscd::VecT<Dim>;
  const double r = 0.01, h = 1e-3;
  const Vec up = nscdtest::up<Dim>();
  Vec side = Vec::Zero();
  side[0] = 1.0;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 0.0);
  sys.addPlane(Vec::Zero(), up, mat);
  sys.addPlane(-40.0 * r * side, side, mat);
  sys.setGravity(-nscdtest::g * up);
  for (int k = 0; k < 3; ++k) sys.addGrain((r + 2.0 * r * k) * up, r, mat);
  // overlapping the wall by 1e-6 r, so that the contact is closed however small eps is
  const int beside = sys.addGrain(-(39.0 + 1e-6) * r * side + 20.0 * r * up, r, mat);
  sys.setExternalForce(beside, -eps * sys.mass(beside) * nscdtest::g * side, nscd::DimTraits<Dim>::zeroAngular());
  EXPECT_TRUE(sys.step(h).converged);
  double wallImpulse = 0.0;
  for (const auto& c : sys.contacts())
    if (c.grain == beside) wallImpulse = c.impulse[0];
  EXPECT_NEAR(wallImpulse, eps * sys.mass(beside) * nscdtest::g * h, 1e-3 * eps * sys.mass(beside) * nscdtest::g * h);
  return sys.heldGrains()[beside];
}

TEST(Held, Spheres) { checkHeld<3>(); }
TEST(Held, Disks) { checkHeld<2>(); }

TEST(Held, RoundOffImpulsePressesNothing) {
  EXPECT_FALSE(heldAgainstWall<3>(1e-14));
  EXPECT_TRUE(heldAgainstWall<3>(1e-9));
  EXPECT_FALSE(heldAgainstWall<2>(1e-14));
  EXPECT_TRUE(heldAgainstWall<2>(1e-9));
}

}  // namespace
