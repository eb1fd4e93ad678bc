// SPDX-License-Identifier: GPL-3.0-or-later
// A vertical tower of 10 grains at rest on a plane: the contact under a grain
// carries the weight of the k grains at and above it, P_n = k m g h, and the top
// drifts less than 1e-9 m in 1e4 steps.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <map>

namespace {

template<int Dim> void checkTower(double restitution) {
  using Vec = nscd::VecT<Dim>;
  const int count = 10;
  const double r = 0.01, h = 1e-3;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, restitution);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  std::vector<int> ids;
  for (int k = 0; k < count; ++k) ids.push_back(sys.addGrain((r + 2.0 * r * k) * nscdtest::up<Dim>(), r, mat));
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  const double m = sys.mass(ids[0]);
  const Vec topStart = sys.position(ids.back());

  auto checkImpulses = [&](const char* when) {
    const auto contacts = sys.contacts();
    int checked = 0;
    for (const auto& c : contacts) {
      // the contact under grain q (wall for q = 0) supports count - q grains
      const int below = c.wall >= 0 ? -1 : std::min(c.grain, c.otherGrain);
      const int above = c.wall >= 0 ? c.grain : std::max(c.grain, c.otherGrain);
      if (c.wall < 0 && above != below + 1) continue;  // not a touching pair
      const double expected = (count - above) * m * nscdtest::g * h;
      EXPECT_LT(nscdtest::relativeError(c.impulse[0], expected), 1e-9) << when << ": contact under grain " << above;
      for (int d = 1; d < Dim; ++d) EXPECT_EQ(c.impulse[d], 0.0);
      ++checked;
    }
    EXPECT_EQ(checked, count) << when;
  };

  for (int s = 0; s < 10000; ++s) {
    const auto report = sys.step(h);
    ASSERT_TRUE(report.converged) << "step " << s;
    if (s == 0) checkImpulses("first step");
  }
  checkImpulses("after 1e4 steps");
  EXPECT_LT((sys.position(ids.back()) - topStart).norm(), 1e-9);
}

TEST(Tower, Spheres) { checkTower<3>(0.0); }
TEST(Tower, SpheresWithRestitution) { checkTower<3>(0.5); }
TEST(Tower, Disks) { checkTower<2>(0.0); }
TEST(Tower, DisksWithRestitution) { checkTower<2>(0.5); }

}  // namespace
