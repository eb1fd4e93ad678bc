// SPDX-License-Identifier: GPL-3.0-or-later
// heldGrains: a grain is held when a chain of pressed contacts links it to
// a wall or a fixed grain. A tower on a plane is held from bottom to top; a
// pair of touching grains in free fall, and a grain merely near the plane
// (no impulse), are not; a grain resting on a fixed grain is.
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

TEST(Held, Spheres) { checkHeld<3>(); }
TEST(Held, Disks) { checkHeld<2>(); }

}  // namespace
