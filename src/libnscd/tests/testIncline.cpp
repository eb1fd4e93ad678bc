// SPDX-License-Identifier: GPL-3.0-or-later
// Disk and sphere on an incline (doc/reference.md section 5): rolling without slip
// iff tan(alpha) <= k mu (k = 3 disk, 3.5 sphere) with a = g sin / (1 + I/(m r^2)),
// otherwise sliding with a = g (sin - mu cos). Constant forces: Moreau-Jean is
// exact to solver tolerance, so accelerations are checked to 1e-8 relative.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

namespace {

struct InclineResult {
  double acceleration;  // along the slope, from v(t) / t
  double slip;          // |v_contact point| / |v| at the end
  double normalDrift;   // change of the centre-plane distance
};

template<int Dim> InclineResult runIncline(double alpha, double mu) {
  using Vec = nscd::VecT<Dim>;
  const double r = 0.02, h = 1e-3;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-13;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, mu, 0.0);
  Vec n = Vec::Zero();  // plane normal, tilted about the out-of-plane axis
  n[0] = -std::sin(alpha);
  n[Dim - 1] = std::cos(alpha);
  sys.addPlane(Vec::Zero(), n, mat);
  const int id = sys.addGrain(r * n, r, mat);
  const Vec gravity = -nscdtest::g * nscdtest::up<Dim>();
  sys.setGravity(gravity);
  const int steps = 500;
  for (int s = 0; s < steps; ++s) {
    const auto report = sys.step(h);
    EXPECT_TRUE(report.converged);
  }
  const Vec down = (gravity - gravity.dot(n) * n).normalized();
  const Vec v = sys.velocity(id);
  Vec contactVelocity = v;  // v + omega x (-r n)
  if constexpr (Dim == 2) {
    const double w = sys.angularVelocity(id);
    contactVelocity += w * r * Vec(n.y(), -n.x());
  } else {
    contactVelocity += sys.angularVelocity(id).cross(-r * n);
  }
  InclineResult res;
  res.acceleration = v.dot(down) / (steps * h);
  res.slip = contactVelocity.norm() / v.norm();
  res.normalDrift = std::abs(sys.position(id).dot(n) - r);
  return res;
}

template<int Dim> void checkIncline() {
  const double k = Dim == 2 ? 3.0 : 3.5;              // rolling threshold tan(alpha) = k mu
  const double inertiaRatio = Dim == 2 ? 0.5 : 0.4;   // I / (m r^2)
  const double alpha = 25.0 * M_PI / 180.0;
  const double muThreshold = std::tan(alpha) / k;
  {  // 2 % above the threshold friction: rolls
    const InclineResult res = runIncline<Dim>(alpha, 1.02 * muThreshold);
    const double aRoll = nscdtest::g * std::sin(alpha) / (1.0 + inertiaRatio);
    EXPECT_LT(nscdtest::relativeError(res.acceleration, aRoll), 1e-8);
    EXPECT_LT(res.slip, 1e-8);
    EXPECT_LT(res.normalDrift, 1e-12);
  }
  {  // 2 % below: slides
    const double mu = 0.98 * muThreshold;
    const InclineResult res = runIncline<Dim>(alpha, mu);
    const double aSlide = nscdtest::g * (std::sin(alpha) - mu * std::cos(alpha));
    EXPECT_LT(nscdtest::relativeError(res.acceleration, aSlide), 1e-8);
    EXPECT_GT(res.slip, 1e-3);
    EXPECT_LT(res.normalDrift, 1e-12);
  }
  {  // frictionless: slides at g sin(alpha) and never spins (tangential work skipped)
    const InclineResult res = runIncline<Dim>(alpha, 0.0);
    EXPECT_LT(nscdtest::relativeError(res.acceleration, nscdtest::g * std::sin(alpha)), 1e-8);
    EXPECT_NEAR(res.slip, 1.0, 1e-12);
  }
}

TEST(Incline, DiskRollSlideThreshold) { checkIncline<2>(); }
TEST(Incline, SphereRollSlideThreshold) { checkIncline<3>(); }

}  // namespace
