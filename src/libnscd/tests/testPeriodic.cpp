// SPDX-License-Identifier: GPL-3.0-or-later
// Periodicity: a grain leaving the box re-enters on the other side with the same
// velocity, and grains touch across the period.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

namespace {

template<int Dim> nscd::Periodicity<Dim> unitBoxPeriodicInX() {
  nscd::Periodicity<Dim> p;
  p.periodic[0] = true;
  p.lo = nscd::VecT<Dim>::Zero();
  p.hi = nscd::VecT<Dim>::Ones();
  return p;
}

template<int Dim> void checkReentry() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  const int mat = sys.addMaterial(1000.0);
  sys.setPeriodicity(unitBoxPeriodicInX<Dim>());
  Vec x = Vec::Constant(0.5);
  x[0] = 0.95;
  Vec v = Vec::Zero();
  v[0] = 1.0;
  const int id = sys.addGrain(x, 0.01, mat, v);
  for (int s = 0; s < 100; ++s) sys.step(1e-3);  // travels 0.1 m: 0.95 -> 1.05 = 0.05
  EXPECT_NEAR(sys.position(id)[0], 0.05, 1e-12);
  for (int d = 1; d < Dim; ++d) EXPECT_EQ(sys.position(id)[d], 0.5);
  EXPECT_EQ(sys.velocity(id)[0], 1.0);
}

// Two equal frictionless grains approach each other across the x period with
// e = 1: they exchange velocities, which only a contact across the period can do.
template<int Dim> void checkContactAcrossPeriod() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  const int mat = sys.addMaterial(1000.0);
  sys.setContactLaw(mat, mat, 0.0, 1.0);
  sys.setPeriodicity(unitBoxPeriodicInX<Dim>());
  const double r = 0.05;
  Vec xa = Vec::Constant(0.5), xb = Vec::Constant(0.5), va = Vec::Zero(), vb = Vec::Zero();
  xa[0] = 0.06;  // gap across the period: 0.06 + (1 - 0.94) - 2 r = 0.02
  xb[0] = 0.94;
  va[0] = -0.2;
  vb[0] = 0.3;
  const int a = sys.addGrain(xa, r, mat, va), b = sys.addGrain(xb, r, mat, vb);
  bool sawImageContact = false;
  for (int s = 0; s < 100; ++s) {  // they meet after 0.02 / 0.5 = 0.04 s
    sys.step(1e-3);
    for (const auto& c : sys.contacts())
      if (c.otherGrain >= 0 && c.image[0] != 0 && c.impulse[0] > 0.0) sawImageContact = true;
  }
  EXPECT_TRUE(sawImageContact);
  EXPECT_NEAR(sys.velocity(a)[0], 0.3, 1e-12);
  EXPECT_NEAR(sys.velocity(b)[0], -0.2, 1e-12);
}

TEST(Periodic, ReentersOtherSide2D) { checkReentry<2>(); }
TEST(Periodic, ReentersOtherSide3D) { checkReentry<3>(); }
TEST(Periodic, ContactAcrossPeriod2D) { checkContactAcrossPeriod<2>(); }
TEST(Periodic, ContactAcrossPeriod3D) { checkContactAcrossPeriod<3>(); }

TEST(Periodic, PeriodTooShortIsRejected) {
  nscd::System<2> sys;
  const int mat = sys.addMaterial(1000.0);
  nscd::Periodicity<2> p;
  p.periodic = {true, false};
  p.hi = {0.1, 1.0};
  sys.setPeriodicity(p);
  sys.addGrain({0.05, 0.5}, 0.04, mat);
  EXPECT_THROW(sys.step(1e-3), nscd::InputError);
}

}  // namespace
