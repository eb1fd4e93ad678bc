// SPDX-License-Identifier: GPL-3.0-or-later
// Implicit linear drag: with m / beta = 1e-4 s and h = 1e-2 s the grain relaxes to
// u_f + F / beta monotonically (error factor m / (m + h beta) = 1/101 per step); the drag
// torque likewise.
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

// The drag torque, implicit the same way: a grain spinning in a fluid that turns at Omega_f
// (inertia / betaRot = 1e-4 s, h = 1e-2 s) relaxes to Omega_f + T / betaRot by the factor
// I / (I + h betaRot) per step, and its centre does not move.
template<int Dim> void checkStiffDragTorque() {
  using Vec = nscd::VecT<Dim>;
  using AngVec = nscd::AngVecT<Dim>;
  nscd::System<Dim> sys;
  sys.setGravity(Vec::Zero());
  const int mat = sys.addMaterial(2500.0);
  AngVec spin0, fluidSpin, torque;
  if constexpr (Dim == 2) {
    spin0 = 300.0, fluidSpin = -20.0, torque = 0.0;
  } else {
    spin0 = AngVec(300.0, -100.0, 50.0), fluidSpin = AngVec(-20.0, 0.0, 10.0);
    torque = AngVec::Zero();
  }
  const int id = sys.addGrain(Vec::Zero(), 5e-4, mat, Vec::Zero(), spin0);
  const double I = sys.grains().inertia[sys.indexOf(id)], betaRot = I / 1e-4, h = 1e-2;
  if constexpr (Dim == 2) torque = 2.0 * betaRot;
  else torque = AngVec(0.0, 2.0 * betaRot, 0.0);
  sys.setDrag(id, 0.0, Vec::Zero(), betaRot, fluidSpin);
  sys.setExternalForce(id, Vec::Zero(), torque);
  const AngVec terminal = fluidSpin + torque / betaRot;
  const double factor = I / (I + h * betaRot);
  AngVec previousError = sys.angularVelocity(id) - terminal;
  for (int s = 0; s < 8; ++s) {
    sys.step(h);
    const AngVec error = sys.angularVelocity(id) - terminal;
    // the exact factor, to round-off of the spin itself (about 1e-16 of the terminal spin)
    if constexpr (Dim == 2) {
      EXPECT_NEAR(error, factor * previousError, 1e-12 * std::abs(previousError) + 1e-15 * std::abs(terminal));
    } else {
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(error[d], factor * previousError[d],
                    1e-12 * std::abs(previousError[d]) + 1e-15 * terminal.norm());
    }
    previousError = error;
  }
  if constexpr (Dim == 2) EXPECT_LT(std::abs(previousError), 1e-12 * std::abs(terminal));
  else EXPECT_LT(previousError.norm(), 1e-12 * terminal.norm());
  EXPECT_EQ(sys.position(id), Vec::Zero());
}

TEST(Drag, TorqueRelaxesSpinToTheFluids2D) { checkStiffDragTorque<2>(); }
TEST(Drag, TorqueRelaxesSpinToTheFluids3D) { checkStiffDragTorque<3>(); }

}  // namespace
