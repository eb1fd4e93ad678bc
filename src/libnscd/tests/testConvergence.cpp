// SPDX-License-Identifier: GPL-3.0-or-later
// The NLGS stopping test (SolverSettings) on hyperstatic packings: every step of
// a lattice at rest converges, and the lattice stays at rest to the tolerance.
// (The coupled packed bed of tests/coupling/packedBed is the case in which a
// redundant contact flickering at 1e-20 of the others' impulses held a converged
// solve at the sweep cap before the guard's exception; this dry lattice does not
// flicker, so it guards the rest of the stopping test.)
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

// A simple cubic lattice of equal touching spheres (disks in 2D) on a floor
// inside four (two) side walls that touch the outer grains: every grain has
// redundant contacts, so the static impulses are not unique.
template<int Dim> void latticeOnAPlate(nscd::System<Dim>& sys, int nx, int layers, double r) {
  using Vec = nscd::VecT<Dim>;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.4, 0.0);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  for (int d = 0; d < Dim - 1; ++d) {
    Vec n = Vec::Zero();
    n[d] = 1.0;
    sys.addPlane(Vec::Zero(), n, mat);
    sys.addPlane(2.0 * r * nx * n, -n, mat);
  }
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < (Dim == 3 ? nx : 1); ++j) {
        Vec x = Vec::Zero();
        x[0] = (2 * i + 1) * r;
        if constexpr (Dim == 3) x[1] = (2 * j + 1) * r;
        x[Dim - 1] = (2 * l + 1) * r;
        sys.addGrain(x, r, mat);
      }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
}

template<int Dim> void checkHyperstaticLattice() {
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-6;
  sys.settings().solver.maxIterations = 2000;
  const int nx = 4, layers = 6;
  const double r = 5e-5, h = 1e-2;  // the coupled packed bed's grains and step
  latticeOnAPlate<Dim>(sys, nx, layers, r);
  int worst = 0;
  for (int s = 0; s < 200; ++s) {
    const nscd::StepReport report = sys.step(h);
    ASSERT_TRUE(report.converged) << "step " << s << ": " << report.iterations << " sweeps, residual "
                                  << report.residual;
    worst = std::max(worst, report.iterations);
  }
  // at rest: the lattice carries its weight; the velocity error is set by the
  // tolerance, measured 1.2e-6 (2D) and 4.3e-7 (3D) of g h
  double speed = 0.0;
  for (const auto& v : sys.grains().velocity) speed = std::max(speed, v.norm());
  EXPECT_LT(speed, 1e-5 * nscdtest::g * h);
  std::printf("lattice %dD: at most %d sweeps per step\n", Dim, worst);
}

TEST(Convergence, HyperstaticLatticeConverges2D) { checkHyperstaticLattice<2>(); }
TEST(Convergence, HyperstaticLatticeConverges3D) { checkHyperstaticLattice<3>(); }

}  // namespace
