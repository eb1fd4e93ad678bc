// SPDX-License-Identifier: GPL-3.0-or-later
// A frictional contact problem dumped to a file and replayed gives bit-identical
// impulses and velocities; the dump itself round-trips exactly; a file the solver
// cannot represent is refused.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace {

template<int Dim> void checkDumpReplay() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  sys.settings().recordContactProblem = true;
  sys.settings().solver.tolerance = 1e-9;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.4, 0.3);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.0004, 0.0004);
  const int side = Dim == 2 ? 12 : 5;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < (Dim == 2 ? 1 : side); ++k) {
        Vec x;
        x[0] = 0.021 * i + jitter(rng);
        x[1] = 0.021 * j + 0.011;
        if constexpr (Dim == 3) {
          x[1] = 0.021 * j + jitter(rng);
          x[2] = 0.021 * k + 0.011;
        }
        sys.addGrain(x, 0.01, mat);
      }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  for (int s = 0; s < 40; ++s) sys.step(1e-3);
  // the system's own solution of the recorded problem
  const std::vector<nscd::ContactInfo<Dim>> solved = sys.contacts();
  ASSERT_GT(solved.size(), 20u);
  const std::string path = ::testing::TempDir() + "nscd_problem_" + std::to_string(Dim) + "d.txt";
  sys.writeLastContactProblem(path);

  nscd::ContactProblem<Dim> replay = nscd::readContactProblem<Dim>(path);
  const auto& recorded = sys.lastContactProblem();
  ASSERT_EQ(replay.contacts.size(), recorded.contacts.size());
  for (std::size_t k = 0; k < recorded.velocity.size(); ++k) ASSERT_EQ(replay.velocity[k], recorded.velocity[k]);
  for (std::size_t c = 0; c < recorded.contacts.size(); ++c) {
    ASSERT_EQ(replay.contacts[c].impulse, recorded.contacts[c].impulse);  // warm start survives exactly
    ASSERT_EQ(replay.contacts[c].gapAtTheta, recorded.contacts[c].gapAtTheta);
  }

  nscd::solveNlgs(replay, sys.settings().solver);
  int nonZero = 0;
  for (std::size_t c = 0; c < solved.size(); ++c) {
    for (int d = 0; d < Dim; ++d) ASSERT_EQ(replay.contacts[c].impulse[d], solved[c].impulse[d]) << "contact " << c;
    nonZero += solved[c].impulse[0] > 0.0;
  }
  EXPECT_GT(nonZero, 10);
  for (int k = 0; k < sys.grains().size(); ++k) ASSERT_EQ(replay.velocity[k], sys.grains().velocity[k]);
  std::remove(path.c_str());
}

TEST(DumpReplay, BitIdentical2D) { checkDumpReplay<2>(); }
TEST(DumpReplay, BitIdentical3D) { checkDumpReplay<3>(); }

TEST(DumpReplay, MissingFileRaises) {
  EXPECT_THROW(nscd::readContactProblem<3>("/nonexistent/problem.txt"), nscd::InputError);
}

}  // namespace

// The solver recomputes the tangents from the normal; a file whose tangents are
// another basis cannot be represented and is refused (rather than solved in a
// silently different frame).
TEST(DumpReplay, ForeignTangentsRaise) {
  nscd::ContactProblem<3> p;
  p.hTheta = 5e-4;
  p.velocity = {Eigen::Vector3d(0, 0, -1e-2), Eigen::Vector3d::Zero()};
  p.angularVelocity = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  p.invMass = {1.0, 0.0};
  p.invInertia = {1.0, 0.0};
  nscd::ContactProblem<3>::Contact c;
  c.a = 0;
  c.b = 1;
  c.normal = Eigen::Vector3d(0, 0, -1);
  c.wn = c.wt = 1.0;
  c.friction = 0.5;
  p.contacts.push_back(c);
  const std::string path = ::testing::TempDir() + "nscd_tangents.txt";
  nscd::writeContactProblem(p, path);
  EXPECT_NO_THROW(nscd::readContactProblem<3>(path));
  // swap the two tangents of the contact line: still orthonormal, but not tangentBasis(n)
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::array<Eigen::Vector3d, 2> t = nscd::tangentBasis<3>(c.normal);
  auto hex = [](const Eigen::Vector3d& v) {
    std::string s;
    char buffer[64];
    for (int d = 0; d < 3; ++d) {
      std::snprintf(buffer, sizeof buffer, " %a", v[d]);
      s += buffer;
    }
    return s;
  };
  const std::size_t at = text.find(hex(t[0]) + hex(t[1]));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, hex(t[0]).size() + hex(t[1]).size(), hex(t[1]) + hex(t[0]));
  std::ofstream(path) << text;
  EXPECT_THROW(nscd::readContactProblem<3>(path), nscd::InputError);
  std::remove(path.c_str());
}
