// SPDX-License-Identifier: GPL-3.0-or-later
// Implicit linear drag: with m / beta = 1e-4 s and h = 1e-2 s the grain relaxes to
// u_f + F / beta monotonically (error factor m / (m + h beta) = 1/101 per step).
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

namespace {

template<int Dim> void checkStiffDrag() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  const int mat = sys.addMaterial(2500.0);
  const int id = sys.addGrain(Vec::Zero(), 5e-4, mat);
  const double m = sys.mass(id), beta = m / 1e-4, h = 1e-2;
  const Vec uf = Vec::LinSpaced(0.01, -0.02), force = Vec::Constant(2.0 * m);
  sys.setDrag(id, beta, uf);
  sys.setExternalForce(id, force);
  const Vec terminal = uf + force / beta;
  Vec previousError = sys.velocity(id) - terminal;
  const double factor = m / (m + h * beta);
  for (int s = 0; s < 8; ++s) {
    sys.step(h);
    const Vec error = sys.velocity(id) - terminal;
    for (int d = 0; d < Dim; ++d) {
      // no overshoot: the error keeps its sign and shrinks by the exact factor
      if (previousError[d] != 0.0) EXPECT_GE(error[d] * previousError[d], 0.0);
      EXPECT_NEAR(error[d], factor * previousError[d], 1e-15 + 1e-12 * std::abs(previousError[d]));
    }
    previousError = error;
  }
  EXPECT_LT((sys.velocity(id) - terminal).norm(), 1e-12 * terminal.norm());
}

TEST(Drag, StiffResponseRelaxesWithoutOscillation2D) { checkStiffDrag<2>(); }
TEST(Drag, StiffResponseRelaxesWithoutOscillation3D) { checkStiffDrag<3>(); }

}  // namespace
