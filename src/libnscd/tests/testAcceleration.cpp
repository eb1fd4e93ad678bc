// SPDX-License-Identifier: GPL-3.0-or-later
// NLGS with Nesterov extrapolation and restart (SolverSettings::acceleration):
// on a frictional pile in a box it converges to a solution that satisfies the
// contact law (Signorini-Newton, Coulomb cone, sliding against the slip), in 2D
// with the same end-of-step velocities as plain NLGS; on a tower at rest it gives
// the static impulses k m g h. Every sweep order (SolverSettings::sweepOrder)
// converges to a solution of the contact law. With Nesterov per block of contacts
// (SolverSettings::nesterovBlockContacts) the end-of-step velocities stay those of
// the impulses (free velocity + W P, to round-off) and solve the contact law, also
// when converged blocks sit out sweeps (SolverSettings::quietBlockRevisit).
#include "nscdTestUtil.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

namespace {

using Acceleration = nscd::SolverSettings::Acceleration;

// The scene of the pile problems: a lattice of grains dropped into a box of planes,
// stepped 150 times (a dense frictional pile, still collapsing); returns the next
// step's contact problem, warm start included.
template<int Dim> nscd::ContactProblem<Dim> pileScene() {
  using Vec = nscd::VecT<Dim>;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-6;
  sys.settings().solver.acceleration = Acceleration::none;  // the scene, independent of the default
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.4, 0.0);
  const int nx = Dim == 3 ? 4 : 8, layers = Dim == 3 ? 6 : 12;
  const double r = 0.01, spacing = 2.5 * r, width = nx * spacing;
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  for (int d = 0; d < Dim - 1; ++d) {
    Vec n = Vec::Zero();
    n[d] = 1.0;
    sys.addPlane(Vec::Zero(), n, mat);
    sys.addPlane(width * n, -n, mat);
  }
  int k = 0;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < (Dim == 3 ? nx : 1); ++j, ++k) {
        Vec x = Vec::Zero();
        x[0] = (i + 0.5) * spacing + 1e-3 * ((k * 7) % 5 - 2) / 2.0;  // break the symmetry
        if constexpr (Dim == 3) x[1] = (j + 0.5) * spacing + 1e-3 * ((k * 3) % 5 - 2) / 2.0;
        x[Dim - 1] = 1.2 * r + l * spacing;
        sys.addGrain(x, r * (0.9 + 0.2 * ((k * 13) % 7) / 6.0), mat);
      }
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  for (int s = 0; s < 150; ++s) sys.step(1e-3);
  sys.settings().recordContactProblem = true;
  sys.step(1e-3);
  return sys.lastContactProblem();
}

std::string pileFile(int dim) { return std::string(NSCD_TEST_DATA_DIR) + "/pile" + std::to_string(dim) + "d.txt"; }

// The pile problem the tests solve: pileScene's, read from tests/data. A file, not
// the scene itself: the pile is collapsing, so its problem depends on every rounding
// of the 150 steps before, and any change to the library's arithmetic gave the tests
// another problem (between steps 140 and 150 the 2D pile has 66 to 113 contacts with
// an impulse). Written by the disabled test PileData.Write (see there).
template<int Dim> nscd::ContactProblem<Dim> pileProblem() { return nscd::readContactProblem<Dim>(pileFile(Dim)); }

// The contact law on a solved problem, relative velocities evaluated here.
template<int Dim> void checkContactLaw(const nscd::ContactProblem<Dim>& p, const char* which) {
  using Vec = nscd::VecT<Dim>;
  const double vTol = 1e-9;
  int sticking = 0, sliding = 0;
  for (const auto& c : p.contacts) {
    Vec u = p.velocity[c.b] - p.velocity[c.a];
    if constexpr (Dim == 2) u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]) * c.tangents()[0];
    else u -= (c.leverB * p.angularVelocity[c.b] + c.leverA * p.angularVelocity[c.a]).cross(c.normal);
    const double un = u.dot(c.normal);
    const Vec ut = u - un * c.normal;
    Vec pt = Vec::Zero();
    for (int d = 1; d < Dim; ++d) pt += c.impulse[d] * c.tangents()[d - 1];
    const double pn = c.impulse[0];
    ASSERT_GE(pn, 0.0) << which;
    ASSERT_LE(pt.norm(), c.friction * pn * (1.0 + 1e-12)) << which;
    if (pn == 0.0) {
      // open (the predicted gap stays positive), or closed and separating: Signorini
      // with P_n = 0 (ContactProblem: the law)
      if (c.gapAtTheta + p.hTheta * un < -1e-12) EXPECT_GE(un, c.targetNormalVelocity - vTol) << which;
      continue;
    }
    EXPECT_NEAR(un, c.targetNormalVelocity, vTol) << which;
    if (pt.norm() < c.friction * pn * (1.0 - 1e-9)) {
      ++sticking;
      EXPECT_LT(ut.norm(), 1e-8) << which;
    } else if (ut.norm() > 1e-8) {
      ++sliding;
      EXPECT_NEAR(pt.dot(ut) / (pt.norm() * ut.norm()), -1.0, 1e-6) << which;
    }
  }
  EXPECT_GT(sticking, 0) << which;
  std::printf("%s: %d sticking, %d sliding\n", which, sticking, sliding);
}

template<int Dim> void checkPile() {
  using Vec = nscd::VecT<Dim>;
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  nscd::ContactProblem<Dim> plain = problem, accelerated = problem;
  nscd::SolverSettings settings;
  settings.tolerance = 1e-12;
  settings.maxIterations = 200000;
  settings.acceleration = Acceleration::none;
  const nscd::SolveReport plainReport = nscd::solveNlgs(plain, settings);
  settings.acceleration = Acceleration::nesterov;
  const nscd::SolveReport report = nscd::solveNlgs(accelerated, settings);
  ASSERT_TRUE(plainReport.converged);
  ASSERT_TRUE(report.converged);
  std::printf("pile %dD: %zu contacts, %d active; sweeps to 1e-12: plain %d, Nesterov %d\n", Dim,
              problem.contacts.size(), report.activeContacts, plainReport.iterations, report.iterations);
  EXPECT_GT(report.activeContacts, static_cast<int>(problem.velocity.size()));  // a real multi-contact pile

  checkContactLaw<Dim>(accelerated, "Nesterov");
  checkContactLaw<Dim>(plain, "plain");
  const nscd::ContactProblem<Dim>& p = accelerated;
  // Same motion as plain NLGS in 2D (g h = 1e-2 m/s is the velocity scale of the
  // step). Not in 3D: there this pile's Coulomb problem has (at least) two
  // solutions, both satisfying the law to 1e-9 above, 4.5e-3 m/s apart, and each
  // method finds a different one; the frictional contact problem need not have a
  // unique solution.
  double worst = 0.0;
  for (std::size_t k = 0; k < p.velocity.size(); ++k)
    worst = std::max(worst, (p.velocity[k] - plain.velocity[k]).norm());
  if (Dim == 2) EXPECT_LT(worst, 1e-9) << "largest end-of-step velocity difference to plain NLGS (m/s)";
  std::printf("pile %dD: max |v - v_plain| = %.2e m/s\n", Dim, worst);
}

TEST(Acceleration, PileMatchesPlainNlgs3D) { checkPile<3>(); }
TEST(Acceleration, PileMatchesPlainNlgs2D) { checkPile<2>(); }

template<int Dim> void checkTower() {
  using Vec = nscd::VecT<Dim>;
  const int count = 10;
  const double r = 0.01, h = 1e-3;
  nscd::System<Dim> sys;
  sys.settings().solver.tolerance = 1e-12;
  sys.settings().solver.acceleration = Acceleration::nesterov;
  const int mat = sys.addMaterial(2500.0);
  sys.setContactLaw(mat, mat, 0.5, 0.0);
  sys.addPlane(Vec::Zero(), nscdtest::up<Dim>(), mat);
  for (int k = 0; k < count; ++k) sys.addGrain((r + 2.0 * r * k) * nscdtest::up<Dim>(), r, mat);
  sys.setGravity(-nscdtest::g * nscdtest::up<Dim>());
  const double m = sys.mass(0);
  const Vec topStart = sys.position(count - 1);
  for (int s = 0; s < 1000; ++s) ASSERT_TRUE(sys.step(h).converged) << "step " << s;
  int checked = 0;
  for (const auto& c : sys.contacts()) {
    const int above = c.wall >= 0 ? c.grain : std::max(c.grain, c.otherGrain);
    if (c.wall < 0 && std::abs(c.grain - c.otherGrain) != 1) continue;
    EXPECT_LT(nscdtest::relativeError(c.impulse[0], (count - above) * m * nscdtest::g * h), 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, count);
  EXPECT_LT((sys.position(count - 1) - topStart).norm(), 1e-10);
}

TEST(Acceleration, Tower3D) { checkTower<3>(); }

// Every sweep order converges on the pile to a solution of the contact law, and
// the orders really differ (one sweep from the same warm start gives other
// impulses). Their motions are not compared: the 2D pile's problem has more than
// one solution as well (the backward sweeps end on one 0.24 m/s away from the
// forward one, both satisfying the law); forward and symmetric end together.
template<int Dim> void checkSweepOrders() {
  using Order = nscd::SolverSettings::SweepOrder;
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  nscd::ContactProblem<Dim> forward = problem;
  nscd::SolverSettings settings;
  settings.tolerance = 1e-12;
  settings.maxIterations = 200000;
  ASSERT_TRUE(nscd::solveNlgs(forward, settings).converged);
  for (const Order order : {Order::backward, Order::symmetric}) {
    const char* name = order == Order::backward ? "backward" : "symmetric";
    nscd::SolverSettings s = settings;
    s.sweepOrder = order;
    nscd::ContactProblem<Dim> p = problem, oneSweepForward = problem, oneSweep = problem;
    const nscd::SolveReport report = nscd::solveNlgs(p, s);
    ASSERT_TRUE(report.converged) << name;
    checkContactLaw<Dim>(p, name);
    nscd::SolverSettings one = s;
    one.maxIterations = 1;
    nscd::solveNlgs(oneSweep, one);
    one.sweepOrder = Order::forward;
    nscd::solveNlgs(oneSweepForward, one);
    double firstSweepDifference = 0.0;
    for (std::size_t k = 0; k < problem.contacts.size(); ++k)
      firstSweepDifference =
          std::max(firstSweepDifference, (oneSweep.contacts[k].impulse - oneSweepForward.contacts[k].impulse).norm());
    if (order == Order::backward) EXPECT_GT(firstSweepDifference, 0.0) << "the backward sweep is not a forward one";
    double worst = 0.0;
    for (std::size_t k = 0; k < p.velocity.size(); ++k)
      worst = std::max(worst, (p.velocity[k] - forward.velocity[k]).norm());
    std::printf("pile %dD, %s sweeps: %d sweeps to 1e-12, max |v - v_forward| = %.2e m/s\n", Dim, name,
                report.iterations, worst);
  }
}

// The velocities that the impulses of a solved problem give, from the unsolved
// problem's free velocities, against the solver's own: they must agree to round-off
// whatever the solver extrapolated on the way (Nesterov's steps are affine in the
// impulses, and the body velocities must follow them exactly).
template<int Dim>
double velocityInconsistency(const nscd::ContactProblem<Dim>& unsolved, const nscd::ContactProblem<Dim>& solved) {
  using Vec = nscd::VecT<Dim>;
  std::vector<Vec> v = unsolved.velocity;
  std::vector<nscd::AngVecT<Dim>> w = unsolved.angularVelocity;
  for (const auto& c : solved.contacts) {
    const auto t = c.tangents();
    Vec global = c.impulse[0] * c.normal;
    for (int d = 1; d < Dim; ++d) global += c.impulse[d] * t[d - 1];
    v[c.b] += unsolved.invMass[c.b] * global;
    v[c.a] -= unsolved.invMass[c.a] * global;
    if constexpr (Dim == 2) {
      w[c.b] -= c.leverB * unsolved.invInertia[c.b] * c.impulse[1];
      w[c.a] -= c.leverA * unsolved.invInertia[c.a] * c.impulse[1];
    } else {
      const Vec nCrossP = c.normal.cross(global);
      w[c.b] -= c.leverB * unsolved.invInertia[c.b] * nCrossP;
      w[c.a] -= c.leverA * unsolved.invInertia[c.a] * nCrossP;
    }
  }
  // relative to the largest speed, and to the largest spin
  auto size = [](const nscd::AngVecT<Dim>& x) {
    if constexpr (Dim == 2) return std::abs(x);
    else return x.norm();
  };
  double worstV = 0.0, scaleV = 0.0, worstW = 0.0, scaleW = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (unsolved.invMass[k] == 0.0) continue;
    scaleV = std::max(scaleV, solved.velocity[k].norm());
    worstV = std::max(worstV, (v[k] - solved.velocity[k]).norm());
    scaleW = std::max(scaleW, size(solved.angularVelocity[k]));
    worstW = std::max(worstW, size(w[k] - solved.angularVelocity[k]));
  }
  return std::max(worstV / scaleV, worstW / scaleW);
}

template<int Dim> void checkBlockedNesterov() {
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  nscd::SolverSettings settings;
  settings.tolerance = 1e-12;
  settings.maxIterations = 200000;
  settings.acceleration = Acceleration::nesterov;
  settings.nesterovBlockContacts = 0;
  nscd::ContactProblem<Dim> whole = problem;
  const nscd::SolveReport wholeReport = nscd::solveNlgs(whole, settings);
  ASSERT_TRUE(wholeReport.converged);
  // blocks of 16 contacts: most bodies belong to two or more blocks
  settings.nesterovBlockContacts = 16;
  nscd::ContactProblem<Dim> blocked = problem;
  const nscd::SolveReport report = nscd::solveNlgs(blocked, settings);
  ASSERT_TRUE(report.converged);
  checkContactLaw<Dim>(blocked, "Nesterov per block");
  EXPECT_LT(velocityInconsistency(problem, whole), 1e-12);
  EXPECT_LT(velocityInconsistency(problem, blocked), 1e-12);
  // one block as large as the problem is the whole problem, bit for bit
  settings.nesterovBlockContacts = static_cast<int>(problem.contacts.size());
  nscd::ContactProblem<Dim> oneBlock = problem;
  EXPECT_EQ(nscd::solveNlgs(oneBlock, settings).iterations, wholeReport.iterations);
  for (std::size_t k = 0; k < problem.contacts.size(); ++k)
    ASSERT_EQ(oneBlock.contacts[k].impulse, whole.contacts[k].impulse);
  std::printf("pile %dD: sweeps to 1e-12, Nesterov %d, per block of 16 contacts %d\n", Dim, wholeReport.iterations,
              report.iterations);
}

// SolverSettings::quietBlockRevisit: blocks (of 16 contacts here) that converged
// on their own sit out all but every 4th sweep. The pile is still solved to 1e-12,
// with the velocities of the impulses, in fewer local solves than sweeps x contacts;
// a solved pile stops in as few sweeps as without quiet blocks; plain and Nesterov.
template<int Dim> void checkQuietBlocks() {
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  const long nContacts = static_cast<long>(problem.contacts.size());
  for (const Acceleration acceleration : {Acceleration::none, Acceleration::nesterov}) {
    const char* name = acceleration == Acceleration::none ? "plain, quiet blocks" : "Nesterov, quiet blocks";
    nscd::SolverSettings settings;
    settings.tolerance = 1e-12;
    settings.maxIterations = 200000;
    settings.acceleration = acceleration;
    settings.nesterovBlockContacts = 16;
    settings.quietBlockRevisit = 4;
    nscd::ContactProblem<Dim> p = problem;
    const nscd::SolveReport report = nscd::solveNlgs(p, settings);
    ASSERT_TRUE(report.converged) << name;
    checkContactLaw<Dim>(p, name);
    EXPECT_LT(velocityInconsistency(problem, p), 1e-12) << name;
    EXPECT_LT(report.contactUpdates, report.iterations * nContacts) << name << ": no block sat out a sweep";
    // warm-started from its own solution the pile is solved in the first sweep or
    // two, as without quiet blocks: the stopping test does not wait for a full sweep
    nscd::SolverSettings everyBlock = settings;
    everyBlock.quietBlockRevisit = 0;
    nscd::ContactProblem<Dim> again = problem, againEveryBlock = problem;
    for (std::size_t k = 0; k < problem.contacts.size(); ++k)
      again.contacts[k].impulse = againEveryBlock.contacts[k].impulse = p.contacts[k].impulse;
    const int sweepsAgain = nscd::solveNlgs(again, settings).iterations;
    EXPECT_EQ(sweepsAgain, nscd::solveNlgs(againEveryBlock, everyBlock).iterations) << name;
    EXPECT_LT(sweepsAgain, 4) << name;
    std::printf("pile %dD, %s: %d sweeps, %.2f of the local solves of full sweeps, velocity inconsistency %.1e\n",
                Dim, name, report.iterations, double(report.contactUpdates) / (double(report.iterations) * nContacts),
                velocityInconsistency(problem, p));
  }
}

// SolverSettings::restartFactor: with the default restart test the pile converges
// to the contact law in less than half the sweeps that Nesterov without restarts
// takes (2D 2030 sweeps to 1e-12, 3D 1086; by default, 2 in 2D and 1.4 in 3D, 397
// and 290), and a factor of 1, the rule before 2026-12-22, solves it too (347 and
// 231 sweeps). (The defaults pay off on the deposits' problems at tolerance 1e-4, see
// SolverSettings, not on this one to 1e-12.)
template<int Dim> void checkRestart() {
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  auto solveWith = [&](double factor, const char* name) {
    nscd::ContactProblem<Dim> p = problem;
    nscd::SolverSettings settings;
    settings.tolerance = 1e-12;
    settings.maxIterations = 200000;
    settings.acceleration = Acceleration::nesterov;
    settings.restartFactor = factor;
    const nscd::SolveReport report = nscd::solveNlgs(p, settings);
    EXPECT_TRUE(report.converged) << name;
    checkContactLaw<Dim>(p, name);
    std::printf("pile %dD, restart %s: %d sweeps\n", Dim, name, report.iterations);
    return report.iterations;
  };
  const int byDefault = solveWith(0.0, "by default");
  const int never = solveWith(std::numeric_limits<double>::infinity(), "never");
  solveWith(1.0, "at 1, the rule before 2026-12-22");
  EXPECT_LT(2 * byDefault, never);
}

TEST(Acceleration, RestartPile2D) { checkRestart<2>(); }
TEST(Acceleration, RestartPile3D) { checkRestart<3>(); }
TEST(Acceleration, QuietBlocksSolvePile2D) { checkQuietBlocks<2>(); }
TEST(Acceleration, QuietBlocksSolvePile3D) { checkQuietBlocks<3>(); }
TEST(Acceleration, BlockedNesterovSolvesPile2D) { checkBlockedNesterov<2>(); }
TEST(Acceleration, BlockedNesterovSolvesPile3D) { checkBlockedNesterov<3>(); }
TEST(SweepOrder, PileSolvedInEveryOrder2D) { checkSweepOrders<2>(); }
TEST(SweepOrder, PileSolvedInEveryOrder3D) { checkSweepOrders<3>(); }
TEST(Acceleration, Tower2D) { checkTower<2>(); }


// SolverSettings::dormantContacts, on a chain: grain 0 runs at 1 m/s into a row of
// grains at rest 1 um apart, all plastic (e = 0). At the start only the first
// contact closes; every other one is dormant, and each joins the sweeps only once
// the grains before it move. The end of the step: the whole row moving at v / N,
// momentum conserved, the same as with every contact swept; for plain NLGS,
// Nesterov, Nesterov per block of 2 contacts (the joined contacts' corrections
// across blocks) and quiet blocks. Without the joins the row would part after grain 1.
// The default (automatic) is on in 2D and off in 3D.
template<int Dim> void checkDormantChain() {
  using Dormancy = nscd::SolverSettings::DormantContacts;
  using Vec = nscd::VecT<Dim>;
  const int count = 8;
  const double r = 0.01, gap = 1e-6, speed = 1.0, h = 1e-3;
  struct Variant {
    const char* name;
    Acceleration acceleration;
    int blockContacts, quietRevisit;
  };
  for (const Variant& variant : {Variant{"plain", Acceleration::none, 0, 0},
                                 Variant{"Nesterov", Acceleration::nesterov, 0, 0},
                                 Variant{"Nesterov per block of 2", Acceleration::nesterov, 2, 0},
                                 Variant{"Nesterov per block of 2, quiet blocks", Acceleration::nesterov, 2, 4}}) {
    std::vector<Vec> end[2];
    for (const Dormancy dormancy : {Dormancy::off, Dormancy::on, Dormancy::automatic}) {
      const bool dormant = dormancy == Dormancy::on || (dormancy == Dormancy::automatic && Dim == 2);
      nscd::System<Dim> sys;
      auto& solver = sys.settings().solver;
      solver.tolerance = 1e-12;
      solver.maxIterations = 100000;
      solver.acceleration = variant.acceleration;
      solver.nesterovBlockContacts = variant.blockContacts;
      solver.quietBlockRevisit = variant.quietRevisit;
      solver.dormantContacts = dormancy;
      const int mat = sys.addMaterial(2500.0);
      sys.setContactLaw(mat, mat, 0.4, 0.0);
      for (int k = 0; k < count; ++k) {
        Vec x = Vec::Zero();
        x[0] = k * (2.0 * r + gap);
        Vec v = Vec::Zero();
        v[0] = k == 0 ? speed : 0.0;
        sys.addGrain(x, r, mat, v);
      }
      const nscd::StepReport report = sys.step(h);
      ASSERT_TRUE(report.converged) << variant.name;
      EXPECT_EQ(report.contacts, count - 1) << variant.name;
      EXPECT_EQ(report.activeContacts, count - 1) << variant.name;
      if (dormant) EXPECT_EQ(report.dormantJoined, count - 2) << variant.name << ": every contact but the first joined";
      else EXPECT_EQ(report.dormantJoined, 0) << variant.name;
      Vec momentum = Vec::Zero();
      for (int k = 0; k < count; ++k) {
        EXPECT_NEAR(sys.velocity(k)[0], speed / count, 1e-9) << variant.name << ", grain " << k;
        momentum += sys.mass(k) * sys.velocity(k);
        if (dormancy != Dormancy::automatic) end[dormant].push_back(sys.velocity(k));
      }
      EXPECT_NEAR(momentum[0], sys.mass(0) * speed, 1e-15 * sys.mass(0) * speed) << variant.name;
    }
    for (int k = 0; k < count; ++k)
      EXPECT_LT((end[1][k] - end[0][k]).norm(), 1e-10) << variant.name << ", grain " << k;
  }
}

// On the pile: the same solution with and without dormant contacts (the law at every
// contact, the velocities those of the impulses, in 2D the same motion), in fewer local
// solves than sweeps x contacts with one block and no quiet blocks.
template<int Dim> void checkDormantPile() {
  const nscd::ContactProblem<Dim> problem = pileProblem<Dim>();
  const long nContacts = static_cast<long>(problem.contacts.size());
  nscd::SolverSettings settings;
  settings.tolerance = 1e-12;
  settings.maxIterations = 200000;
  settings.nesterovBlockContacts = 0;
  settings.dormantContacts = nscd::SolverSettings::DormantContacts::off;
  nscd::ContactProblem<Dim> all = problem, dormant = problem;
  ASSERT_TRUE(nscd::solveNlgs(all, settings).converged);
  settings.dormantContacts = nscd::SolverSettings::DormantContacts::on;
  const nscd::SolveReport report = nscd::solveNlgs(dormant, settings);
  ASSERT_TRUE(report.converged);
  checkContactLaw<Dim>(dormant, "dormant contacts");
  EXPECT_LT(velocityInconsistency(problem, dormant), 1e-12);
  EXPECT_LT(report.contactUpdates, report.iterations * nContacts) << "no contact was dormant";
  double worst = 0.0;
  for (std::size_t k = 0; k < problem.velocity.size(); ++k)
    worst = std::max(worst, (dormant.velocity[k] - all.velocity[k]).norm());
  if (Dim == 2) EXPECT_LT(worst, 1e-9) << "largest end-of-step velocity difference to all contacts swept (m/s)";
  std::printf("pile %dD, dormant contacts: %d sweeps, %.2f of the local solves of full sweeps, %d joined, "
              "max |v - v_all| = %.2e m/s\n", Dim, report.iterations,
              double(report.contactUpdates) / (double(report.iterations) * nContacts), report.dormantJoined, worst);
}

TEST(DormantContacts, ChainJoinsOneByOne2D) { checkDormantChain<2>(); }
TEST(DormantContacts, ChainJoinsOneByOne3D) { checkDormantChain<3>(); }
TEST(DormantContacts, PileMatchesAllContactsSwept2D) { checkDormantPile<2>(); }
TEST(DormantContacts, PileMatchesAllContactsSwept3D) { checkDormantPile<3>(); }

// Regenerates tests/data/pile2d.txt and pile3d.txt from pileScene (run with
// --gtest_also_run_disabled_tests --gtest_filter=PileData.*); the files in the
// repository were written at commit 40c0d9f.
TEST(PileData, DISABLED_Write) {
  nscd::writeContactProblem<2>(pileScene<2>(), pileFile(2));
  nscd::writeContactProblem<3>(pileScene<3>(), pileFile(3));
}

}  // namespace
