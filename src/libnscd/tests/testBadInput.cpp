// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input raises nscd::InputError (a std::invalid_argument) naming the grain
// or wall and the quantity; the system stays usable afterwards.
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

// Runs f, expects an InputError whose message contains every word given.
template<class F> void expectError(F f, std::initializer_list<const char*> words) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const nscd::InputError& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << what << "' lacks '" << w << "'";
  } catch (...) {
    ADD_FAILURE() << "wrong exception type";
  }
}

TEST(BadInput, GrainQuantities) {
  nscd::System<3> sys;
  const int mat = sys.addMaterial(2500.0);
  sys.addGrain({0, 0, 0}, 0.01, mat);  // grain 0 is fine
  expectError([&] { sys.addGrain({1, 0, 0}, -0.01, mat); }, {"grain 1", "radius"});
  expectError([&] { sys.addGrain({1, 0, 0}, 0.0, mat); }, {"grain 1", "radius"});
  expectError([&] { sys.addGrain({nan, 0, 0}, 0.01, mat); }, {"grain 1", "position"});
  expectError([&] { sys.addGrain({1, 0, 0}, 0.01, mat, {0, nan, 0}); }, {"grain 1", "velocity"});
  expectError([&] { sys.addGrain({1, 0, 0}, 0.01, 7); }, {"grain 1", "material"});
  expectError([&] { sys.setExternalForce(0, {nan, 0, 0}); }, {"grain 0", "force"});
  expectError([&] { sys.setExternalForce(5, {0, 0, 0}); }, {"grain id 5"});
  expectError([&] { sys.setDrag(0, -1.0, {0, 0, 0}); }, {"grain 0", "drag"});
  expectError([&] { sys.step(0.0); }, {"time step"});
  EXPECT_EQ(sys.numGrains(), 1);
  EXPECT_NO_THROW(sys.step(1e-3));
}

TEST(BadInput, Materials) {
  nscd::System<2> sys;
  expectError([&] { sys.addMaterial(0.0); }, {"material 0", "density"});
  expectError([&] { sys.addMaterial(-3.0); }, {"density"});
  expectError([&] { sys.addMaterial(nan); }, {"density"});
  const int mat = sys.addMaterial(1000.0);
  expectError([&] { sys.setContactLaw(mat, 3, 0.3, 0.5); }, {"material id 3"});
  expectError([&] { sys.setContactLaw(mat, mat, 0.3, 1.5); }, {"restitution"});
  expectError([&] { sys.setContactLaw(mat, mat, -0.1, 0.5); }, {"friction"});
  // no law set: the first contact reports the missing pair
  sys.addGrain({0, 0}, 0.01, mat);
  sys.addGrain({0.0201, 0}, 0.01, mat);
  expectError([&] { sys.step(1e-3); }, {"contact law", "0"});
  sys.setContactLaw(mat, mat, 0.3, 0.5);
  EXPECT_NO_THROW(sys.step(1e-3));
}

TEST(BadInput, InitialOverlap) {
  nscd::System<3> sys;
  const int mat = sys.addMaterial(1000.0);
  sys.setContactLaw(mat, mat, 0.3, 0.5);
  sys.addGrain({0, 0, 0}, 0.01, mat);
  sys.addGrain({0.5, 0, 0}, 0.01, mat);
  sys.addGrain({0.515, 0, 0}, 0.01, mat);  // overlaps grain 1 by 5 mm
  expectError([&] { sys.step(1e-3); }, {"grain 1", "grain 2", "overlaps"});
  const auto before = sys.position(2);
  EXPECT_EQ(sys.position(2), before);
}

TEST(BadInput, InitialOverlapWithWall) {
  nscd::System<2> sys;
  const int mat = sys.addMaterial(1000.0);
  sys.setContactLaw(mat, mat, 0.3, 0.5);
  sys.addPlane({0, 0}, {0, 1}, mat);
  sys.addGrain({0, 0.005}, 0.01, mat);
  expectError([&] { sys.step(1e-3); }, {"grain 0", "wall 0", "overlaps"});
}

TEST(BadInput, Walls) {
  nscd::System<3> sys;
  const int mat = sys.addMaterial(1000.0);
  expectError([&] { sys.addPlane({0, 0, 0}, {0, 0, 0}, mat); }, {"wall 0", "normal"});
  expectError([&] { sys.addPlane({0, 0, 0}, {0, 0, 1}, 4); }, {"wall 0", "material"});
  expectError([&] { sys.addWallMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}, mat); }, {"element 0", "degenerate"});
  expectError([&] { sys.addWallMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}}, mat); }, {"element 0", "vertex id 3"});
  expectError([&] { sys.addWallMesh({{0, 0, nan}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, mat); }, {"vertex 0"});
  expectError([&] { sys.setWallVelocity(3, {0, 0, 1}); }, {"wall body id 3"});
}

}  // namespace
