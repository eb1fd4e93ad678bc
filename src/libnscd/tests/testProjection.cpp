// SPDX-License-Identifier: GPL-3.0-or-later
// The end-of-step position projection (StepSettings::penetrationTolerance): after
// a solve stopped far from convergence (one sweep), the projected positions leave
// no contact overlapping by more than the projection's stopping threshold (0.1 x
// the tolerance x the smaller radius), also a contact that was open before the
// projection and that the corrections below it close.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace {

// A tower of 10 grains on a plane, touching except for a gap between grains 4 and
// 5 that the step does not close; one NLGS sweep, so the lower contacts are left
// overlapping and the projection pushes grains 0-4 up into grain 5: the contact
// between 4 and 5, open before the projection, must take part in it (a projection
// over the contacts that overlap at its start only leaves grain 4 inside grain 5).
// farGrains more grains rest on the plane far from the tower: the projection must
// not visit their contacts (StepReport::projectionVisits), nor move them.
template<int Dim> void checkTowerProjection(int farGrains) {
  using Vec = nscd::VecT<Dim>;
  const int count = 10, gapAbove = 4;
  const double r = 0.01, h = 1e-2, gap = 4.6e-4, tolerance = 1e-6;
  nscd::System<Dim> sys;
  sys.settings().solver.maxIterations = 1;
  sys.settings().alertDistance = 2e-3;
  sys.settings().penetrationTolerance = tolerance;
  sys.settings().maxProjectionIterations = 100000;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 0.0);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  std::vector<int> ids;
  double height = r;
  for (int k = 0; k < count; ++k) {
    ids.push_back(sys.addGrain(height * nscdtest::up<Dim>(), r, mat));
    height += 2.0 * r + (k == gapAbove ? gap : 0.0);
  }
  std::vector<int> far;
  for (int k = 0; k < farGrains; ++k) {
    Vec x = r * nscdtest::up<Dim>();
    x[0] = (20.0 + 3.0 * k) * r;
    far.push_back(sys.addGrain(x, r, mat));
  }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  const nscd::StepReport report = sys.step(h);
  ASSERT_FALSE(report.converged);  // one sweep: the projection has work to do
  EXPECT_GT(report.projectionIterations, 0);
  const double allowed = 0.1 * tolerance * r * (1.0 + 1e-9);
  EXPECT_LE(report.maxInterpenetration, allowed);
  // the positions themselves (the normals are vertical, so the predicted gaps are exact)
  double worst = r - sys.position(ids[0])[Dim - 1];
  for (int k = 0; k + 1 < count; ++k)
    worst = std::max(worst, 2.0 * r - (sys.position(ids[k + 1]) - sys.position(ids[k])).norm());
  EXPECT_LE(worst, allowed) << "largest overlap after the projection (m)";
  const double gapEnd = (sys.position(ids[gapAbove + 1]) - sys.position(ids[gapAbove])).norm() - 2.0 * r;
  // the test's premise: the contact above grain 4, open before the projection, is
  // closed by it
  EXPECT_LT(gapEnd, 1e-9) << "the gap above grain " << gapAbove << " (m)";
  // only the tower's contacts (the plane's and 9 between its grains) are visited
  const int towerContacts = count;
  EXPECT_GT(report.projectionVisits, 0);
  EXPECT_LE(report.projectionVisits, long(report.projectionIterations) * towerContacts);
  for (int id : far) EXPECT_NEAR(sys.position(id)[Dim - 1], r, 1e-12) << "grain " << id << " away from the tower";
  std::printf("tower %dD beside %d grains: %d projection passes, %ld contacts visited, largest overlap %.2e m, "
              "gap above grain %d %.2e m\n", Dim, farGrains, report.projectionIterations, report.projectionVisits,
              worst, gapAbove, gapEnd);
}

TEST(Projection, TowerAfterOneSweep2D) { checkTowerProjection<2>(0); }
TEST(Projection, TowerAfterOneSweep3D) { checkTowerProjection<3>(0); }
TEST(Projection, TowerBesideRestingGrains2D) { checkTowerProjection<2>(100); }
TEST(Projection, TowerBesideRestingGrains3D) { checkTowerProjection<3>(100); }

}  // namespace
