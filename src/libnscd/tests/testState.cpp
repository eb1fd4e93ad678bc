// SPDX-License-Identifier: GPL-3.0-or-later
// Save/restore for the PIMPLE outer loop: re-running a step from a saved state
// reproduces it bit for bit, and Morton reordering never changes what a stable
// id refers to.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

template<int Dim> void buildPile(nscd::System<Dim>& sys) {
  using Vec = nscd::VecT<Dim>;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 0.2);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    Vec x;
    for (int d = 0; d < Dim; ++d) x[d] = 0.025 * (k % 5) + 0.0005 * u(rng);
    x[Dim - 1] = 0.011 + 0.025 * (k / 5);
    if constexpr (Dim == 3) x[1] = 0.0005 * u(rng);
    sys.addGrain(x, 0.01, mat);
  }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
}

template<int Dim> void checkRerun() {
  nscd::System<Dim> sys;
  sys.settings().reorderInterval = 3;
  buildPile<Dim>(sys);
  for (int s = 0; s < 50; ++s) sys.step(1e-3);
  const auto saved = sys.saveState();
  std::vector<nscd::VecT<Dim>> first;
  for (int outer = 0; outer < 3; ++outer) {
    if (outer > 0) sys.restoreState(saved);
    // the coupled loop changes the fluid forces between outer correctors ...
    for (int id = 0; id < sys.numGrains(); ++id) sys.setExternalForce(id, nscd::VecT<Dim>::Constant(1e-4 * outer));
    for (int s = 0; s < 5; ++s) sys.step(1e-3);
  }
  // ... and the last one with the first forces must match the first run exactly
  sys.restoreState(saved);
  for (int id = 0; id < sys.numGrains(); ++id) sys.setExternalForce(id, nscd::VecT<Dim>::Zero());
  for (int s = 0; s < 5; ++s) sys.step(1e-3);
  std::vector<nscd::VecT<Dim>> rerun;
  for (int id = 0; id < sys.numGrains(); ++id) rerun.push_back(sys.position(id));

  nscd::System<Dim> reference;
  reference.settings().reorderInterval = 3;
  buildPile<Dim>(reference);
  for (int s = 0; s < 55; ++s) reference.step(1e-3);
  for (int id = 0; id < sys.numGrains(); ++id) {
    EXPECT_EQ(rerun[id], reference.position(id)) << "grain " << id;
    EXPECT_EQ(sys.velocity(id), reference.velocity(id)) << "grain " << id;
  }
  EXPECT_EQ(sys.time(), reference.time());
}

TEST(State, RerunFromSavedStateIsBitIdentical2D) { checkRerun<2>(); }
TEST(State, RerunFromSavedStateIsBitIdentical3D) { checkRerun<3>(); }

TEST(State, ReorderKeepsStableIds) {
  // free grains in reverse spatial order: the Morton reorder must permute them,
  // yet position(id) follows each grain's own exact trajectory
  nscd::System<3> sys;
  sys.settings().reorderInterval = 1;
  const int mat = sys.addMaterial(1000.0);
  std::vector<Eigen::Vector3d> x0, v0;
  for (int k = 0; k < 20; ++k) {
    x0.emplace_back(1.0 - 0.05 * k, 0.3 * (k % 3), 0.0);
    v0.emplace_back(0.0, 0.0, 0.01 * k);
    sys.addGrain(x0.back(), 0.01, mat, v0.back());
  }
  for (int s = 0; s < 10; ++s) sys.step(1e-2);
  bool permuted = false;
  for (int id = 0; id < 20; ++id) {
    permuted = permuted || sys.indexOf(id) != id;
    EXPECT_EQ(sys.stableIds()[sys.indexOf(id)], id);
    EXPECT_NEAR((sys.position(id) - (x0[id] + 0.1 * v0[id])).norm(), 0.0, 1e-14);
  }
  EXPECT_TRUE(permuted);
}

// External forces and drag are stored only once set (a dry scene pays nothing
// for them): a scene that sets them all to zero explicitly, from the start, must
// run bit for bit like one that never sets them; grains added afterwards and
// save/restore keep the arrays consistent.
template<int Dim> void checkOptionalArraysAreZeros() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> dry, zeroed;
  for (auto* sys : {&dry, &zeroed}) {
    sys->settings().reorderInterval = 7;
    buildPile<Dim>(*sys);
  }
  for (int id = 0; id < zeroed.numGrains(); ++id) {
    zeroed.setExternalForce(id, Vec::Zero());
    zeroed.setDrag(id, 0.0, Vec::Zero());
  }
  EXPECT_TRUE(dry.grains().externalForce.empty());
  EXPECT_TRUE(dry.grains().dragCoefficient.empty());
  for (int s = 0; s < 40; ++s) {
    dry.step(1e-3);
    zeroed.step(1e-3);
  }
  for (int id = 0; id < dry.numGrains(); ++id) {
    ASSERT_EQ(dry.position(id), zeroed.position(id)) << id;
    ASSERT_EQ(dry.velocity(id), zeroed.velocity(id)) << id;
    ASSERT_EQ(dry.angularVelocity(id), zeroed.angularVelocity(id)) << id;
  }
  // a grain added after the arrays exist gets zeros; one push on the last grain
  const int late = zeroed.addGrain(Vec::Constant(0.2), 0.01, 0);
  EXPECT_EQ(zeroed.grains().externalForce.size(), static_cast<std::size_t>(zeroed.numGrains()));
  EXPECT_EQ(zeroed.grains().fluidVelocity.size(), static_cast<std::size_t>(zeroed.numGrains()));
  const auto saved = zeroed.saveState();
  EXPECT_TRUE(saved.grains.externalForce.empty());  // not part of the state
  Vec push = Vec::Zero();
  push[0] = 1e-3;
  zeroed.setExternalForce(late, push);
  zeroed.setDrag(late - 1, 0.5, push);
  zeroed.step(1e-3);
  const Vec pushedOnce = zeroed.velocity(late);
  EXPECT_GT(pushedOnce[0], 0.0);
  // restore keeps the caller's current forces and drag (by stable id)
  zeroed.restoreState(saved);
  zeroed.step(1e-3);
  EXPECT_EQ(zeroed.velocity(late), pushedOnce);
  // a dry scene that sets a force later on allocates then
  dry.setExternalForce(0, push);
  EXPECT_EQ(dry.grains().externalForce.size(), static_cast<std::size_t>(dry.numGrains()));
  EXPECT_TRUE(dry.grains().dragCoefficient.empty());
  dry.step(1e-3);
}

}  // namespace
TEST(State, OptionalArraysActAsZeros2D) { checkOptionalArraysAreZeros<2>(); }
TEST(State, OptionalArraysActAsZeros3D) { checkOptionalArraysAreZeros<3>(); }
