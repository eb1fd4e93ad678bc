// SPDX-License-Identifier: GPL-3.0-or-later
// Bouncing grain on a plane (doc/reference.md section 5): rebound heights e^(2k) h0,
// impacts at t_k = t0 (1 + 2 sum_{j<=k} e^j), t0 = sqrt(2 h0 / g), rest at
// t0 (1 + e) / (1 - e). Tolerance 0.5 % at h = 1e-4 s.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

struct BounceRecord {
  std::vector<double> impactTimes;
  std::vector<double> apexHeights;  // of the grain's lowest point, after each impact
  double restTime = -1.0;
  double maxInterpenetration = 0.0;
};

template<int Dim> BounceRecord drop(double restitution, double duration) {
  using Vec = nscd::VecT<Dim>;
  const double h0 = 1.0, r = 0.01, h = 1e-4;
  nscd::System<Dim> sys;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.3, restitution);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  const int id = sys.addGrain((h0 + r) * nscdtest::up<Dim>(), r, mat);
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  BounceRecord rec;
  double apex = -1.0;
  const int steps = static_cast<int>(duration / h);
  for (int s = 0; s < steps; ++s) {
    const double t = sys.time();
    const double vBefore = sys.velocity(id)[Dim - 1];
    const auto report = sys.step(h);
    rec.maxInterpenetration = std::max(rec.maxInterpenetration, report.maxInterpenetration);
    const double vAfter = sys.velocity(id)[Dim - 1];
    const double z = sys.position(id)[Dim - 1] - r;
    if (vBefore < 0.0 && vAfter - vBefore > 0.5 * std::abs(vBefore) && std::abs(vBefore) > 10 * nscdtest::g * h) {
      rec.impactTimes.push_back(t);
      if (apex >= 0.0) rec.apexHeights.push_back(apex);
      apex = 0.0;
    }
    if (apex >= 0.0) apex = std::max(apex, z);
    // at rest: speed at round-off level (g h is 1e-3 m/s) while the contact holds
    const bool still = std::abs(vAfter) < 1e-12 && report.activeContacts > 0;
    if (rec.restTime < 0.0 && still) rec.restTime = sys.time();
    if (rec.restTime >= 0.0 && !still) rec.restTime = -1.0;  // not yet for good
  }
  return rec;
}

template<int Dim> void checkBounces(double e) {
  const double h0 = 1.0, t0 = std::sqrt(2.0 * h0 / nscdtest::g);
  const double restExact = t0 * (1.0 + e) / (1.0 - e);
  const BounceRecord rec = drop<Dim>(e, e > 0.0 ? restExact + 1.0 : 1.0);
  ASSERT_GE(rec.impactTimes.size(), e > 0.0 ? 4u : 1u);
  const std::size_t checked = e > 0.0 ? 4 : 1;
  double sum = 0.0;
  for (std::size_t k = 0; k < checked; ++k) {
    if (k > 0) sum += std::pow(e, static_cast<double>(k));
    const double tk = t0 * (1.0 + 2.0 * sum);
    EXPECT_LT(nscdtest::relativeError(rec.impactTimes[k], tk), 5e-3) << "impact " << k;
  }
  if (e > 0.0) {
    for (std::size_t k = 0; k + 1 < checked; ++k) {
      const double hk = std::pow(e, 2.0 * (k + 1)) * h0;
      EXPECT_LT(nscdtest::relativeError(rec.apexHeights[k], hk), 5e-3) << "rebound " << k + 1;
    }
  } else {
    EXPECT_TRUE(rec.apexHeights.empty());  // e = 0: no rebound at all
  }
  ASSERT_GT(rec.restTime, 0.0);
  EXPECT_LT(nscdtest::relativeError(rec.restTime, restExact), 5e-3);
  // the projection keeps interpenetration at most penetrationTolerance x r
  EXPECT_LE(rec.maxInterpenetration, 1e-3 * 0.01);
}

TEST(Bouncing, Restitution0_3D) { checkBounces<3>(0.0); }
TEST(Bouncing, Restitution05_3D) { checkBounces<3>(0.5); }
TEST(Bouncing, Restitution09_3D) { checkBounces<3>(0.9); }
TEST(Bouncing, Restitution0_2D) { checkBounces<2>(0.0); }
TEST(Bouncing, Restitution05_2D) { checkBounces<2>(0.5); }
TEST(Bouncing, Restitution09_2D) { checkBounces<2>(0.9); }

}  // namespace
