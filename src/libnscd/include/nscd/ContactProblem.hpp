// SPDX-License-Identifier: GPL-3.0-or-later
// The frictional contact problem of one Moreau-Jean step and its non-linear
// Gauss-Seidel (NLGS) solver. The problem is self-contained, so it can be
// dumped to a file and replayed bit-identically by the same solver.
#pragma once

#include "nscd/Core.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace nscd {

struct SolverSettings {
  // Convergence measure: the energy-weighted quadratic norm of the impulse change
  // over one sweep relative to that of the impulses themselves,
  //   residual = sqrt( sum_c dP_c^T W_c dP_c / sum_c P_c^T W_c P_c ),
  // with W_c = diag(wn, wt, wt) the contact's Delassus block. Why: it has the
  // units of neither force nor velocity (so one tolerance fits every scene), the
  // W weighting makes light and heavy grains count by the velocity error they
  // cause, and it is the quadratic measure LMGC90 uses for NLGS.
  // Guard for new contacts: a sweep in which a contact changed status (open <->
  // closed) does not count as converged, since a newly closed contact has not yet
  // propagated its impulse to its neighbours, unless that contact's own change
  // is within the tolerance of a typical closed contact's impulse,
  //   dP_c^T W_c dP_c <= tolerance^2 sum_c P_c^T W_c P_c / (closed contacts).
  // Why the exception: in a hyperstatic packing (a lattice on a plate) the
  // impulses are not unique and redundant contacts flicker between 0 and
  // impulses 1e-20 of the others; such a flicker once held a converged solve
  // (residual 5e-17) at the sweep cap.
  // Round-off floor: both tests also accept a change within what rounding the
  // velocities leaves, sum_c (k eps s_c)^2 / wn_c with s_c the speed of the
  // contact's two bodies (centre plus lever times spin) at the start of the solve
  // and k eps = 64 machine epsilons. Why: where the impulses are as small as the
  // round-off of the velocities they act on (grains moving together, an impact
  // just resolved) the relative measure stays of order 1 and the solve would run
  // to the cap (a fast cluster with restitution 1: 10^4 sweeps, residual 1.5e-2).
  double tolerance = 1e-10;
  int maxIterations = 10000;
  double relaxation = 1.0;  // omega in (0, 2): P <- omega P_local + (1 - omega) P_old
  // Acceleration of the sweeps. nesterov: after each sweep (P_k -> P_k+1) the
  // next sweep starts from Y = P_k+1 + beta_k (P_k+1 - P_k), beta_k the Nesterov
  // sequence (t_k+1 = (1 + sqrt(1 + 4 t_k^2)) / 2, beta_k = (t_k - 1) / t_k+1),
  // restarted (beta = 0, t = 1) when the sweep's change grows too much (restartFactor
  // below; adaptive restart, O'Donoghue & Candes 2015). The body velocities are
  // affine in the impulses, so they are extrapolated alike and stay consistent.
  // Each sweep is a plain NLGS sweep, its local solves exact Coulomb (Y may leave
  // the cone, the sweep's output never does), and the residual is the same measure
  // taken on that sweep, so both methods stop at the same criterion. Costs two
  // extra vectors (impulses, body velocities) and ~20 % per sweep. The default: it
  // halves the sweeps of the dry deposits (benchmarks/dryDeposit/solver.md) and
  // costs 10-20 % on problems that converge in a few sweeps.
  enum class Acceleration { none, nesterov };
  Acceleration acceleration = Acceleration::nesterov;
  // Nesterov's restart test: a sequence (of a block, below) restarts when its sweep's
  // change (the square root of the residual's numerator, on the block) exceeds
  // restartFactor x the smallest change since its last restart. 1 restarts on any
  // growth; infinity never restarts. Why more than 1: every contact that opens or
  // closes kicks the change up for a sweep or two, and restarting on each kick threw
  // the momentum away (the rule until 2026-12-22); comparing with the smallest change
  // rather than the previous one still restarts a sequence that drifts upwards over
  // many sweeps by less than the factor each (a factor on the previous change did not
  // converge on some deposit problems). <= 0 (default): 2 in 2D, 1.4 in 3D. Measured
  // on the deposit windows (benchmarks/dryDeposit/README.md), local solves per step
  // against a factor of 1: 2D -29 to -45 % (N = 1e3, 5 seeds) and -50 % (1e5); 3D at
  // 1.4 -26 to -35 % (N = 1e3), -52 % (1e4), -20 % (1e5). In 3D, 1.4 did better than 2
  // on the replays of N = 1e4 and 1e5 (README).
  double restartFactor = 0.0;
  // Order in which a sweep visits the contacts (stored in the grains' spatial
  // order). A Gauss-Seidel sweep carries information along its own direction in
  // one sweep but against it only one neighbour per sweep; symmetric alternates
  // forward and backward sweeps, so both directions are covered every two sweeps.
  enum class SweepOrder { forward, backward, symmetric };
  SweepOrder sweepOrder = SweepOrder::forward;
  // Nesterov per block of contacts: the contacts, in the grains' spatial order, are
  // cut into runs of this many, and each run has its own Nesterov sequence and
  // restart test, on its own part of the sweep's change (the stopping test stays
  // the global one above). Why: each contact that opens or closes kicks the change
  // up, and with one sequence for the whole problem every kick anywhere restarts
  // the momentum everywhere; the wider the bed, the more often (2D deposit window,
  // N = 1e4: a restart every 4.7 sweeps, against every 14 at N = 1e3). Per block,
  // a kick restarts its own region only. The body velocities stay exactly those of
  // the impulses: a body is extrapolated with its home block's factor, and each
  // contact of another block on it adds its impulse step times the difference of
  // the two factors. 0: one block (the whole problem); -1 (default): 2048 in 2D
  // and one block in 3D. Measured (benchmarks/dryDeposit/README.md): 2D deposit
  // windows N = 1e4 / 1e5, 183 -> 142 / 243 -> 173 sweeps per step and 15-20 % less
  // CPU; in 3D fewer sweeps (133 -> 115 at N = 1e4) but as much more work per
  // sweep, since a compact 3D block has far more contacts across its boundary.
  int nesterovBlockContacts = -1;
  // Quiet blocks (with more than one block): a block whose own relative change
  // over a sweep was within the tolerance, with no contact of it opening or
  // closing, is swept again only every quietBlockRevisit-th sweep, when all
  // blocks are; the stopping test is taken only on sweeps that swept every block
  // (those, the sweep at maxIterations, and any sweep while no block is quiet, so
  // a problem solved in one or two sweeps still stops there). Why: the stopping test is global, and
  // in a wide bed the step waits for the slowest of ~100 blocks while the typical
  // one converged long before (2D deposit window, N = 1e5: the blocks' last sweep
  // above the tolerance has a median of 490 against 589 for the slowest;
  // benchmarks/dryDeposit/README.md). With Nesterov a block is not extrapolated
  // around a sweep it sits out. 0: every block every sweep. Default 4: 2D deposit
  // windows N = 1e5, 15-20 % fewer local solves per step (4 % at N = 1e3, where there
  // are one or two blocks), with the contact-law error at the stop no larger.
  int quietBlockRevisit = 4;
  // Dormant contacts: a contact without impulse whose predicted gap exceeds a margin
  // at the start of the solve (the warm start applied) takes no part in the sweeps.
  // After sweeps 1, 2, 4, 8, ... and when the stopping test is met, every dormant
  // contact that the current velocities close (predicted gap <= 0 with P = 0) joins
  // them, in a block of its own at the end of the sweep, and the solve goes on. So
  // the solution satisfies the same law and stopping test at every contact (a
  // dormant one has P = 0 and is open), and only the contacts that need it are
  // swept. Why: the alert distance must catch every pair that could close within the
  // step at the fastest grain's speed, so while layers land about half the contacts
  // handed to the solver are open and stay so, and every sweep revisited them.
  // automatic (default): on in 2D, off in 3D. Measured on the deposit windows
  // (benchmarks/dryDeposit/README.md, CPU per grain-step, N = 1e3 / 1e5): 2D -16 % /
  // -22 %, half the local solves; 3D -12 % / +9 %: at N = 1e5 the contacts that join
  // raise the sweeps from 78 to 117 per step, and no margin tried avoided it.
  enum class DormantContacts { automatic, on, off };
  DormantContacts dormantContacts = DormantContacts::automatic;
};

struct SolveReport {
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
  int activeContacts = 0;  // contacts with a non-zero normal impulse
  long contactUpdates = 0;  // local solves done: over the sweeps, the contacts swept (not the dormant ones, nor the quiet blocks)
  int dormantJoined = 0;    // dormant contacts that joined the sweeps (SolverSettings::dormantContacts)
};

// Orthonormal tangent basis of a unit normal (Duff et al. 2017, "Building an
// orthonormal basis, revisited", JCGT 6(1)).
template<int Dim> std::array<VecT<Dim>, Dim - 1> tangentBasis(const VecT<Dim>& normal);

template<> inline std::array<Eigen::Vector2d, 1> tangentBasis<2>(const Eigen::Vector2d& n) {
  return {Eigen::Vector2d(-n.y(), n.x())};
}

template<> inline std::array<Eigen::Vector3d, 2> tangentBasis<3>(const Eigen::Vector3d& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  const Eigen::Vector3d t1(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  return {t1, n.cross(t1)};
}

template<int Dim> struct ContactProblem {
  using Vec = VecT<Dim>;
  using AngVec = AngVecT<Dim>;
  using LocalVec = Eigen::Matrix<double, Dim, 1>;  // (normal, tangent[, tangent2])

  // The vectors first and the ints last: no padding around the 16-byte aligned
  // 2D vectors (96 B in 2D, 112 B in 3D).
  struct Contact {
    Vec normal = Vec::Zero();            // unit, from a to b; the tangents are tangentBasis(normal)
    LocalVec impulse = LocalVec::Zero(); // in: warm start; out: solution
    double leverA = 0.0, leverB = 0.0;   // centre-to-contact distances (0 for walls)
    double wn = 0.0, wt = 0.0;           // Delassus block diag(wn, wt, wt)
    double friction = 0.0;
    double targetNormalVelocity = 0.0;   // -e u_n^- (Newton restitution)
    double gapAtTheta = 0.0;             // g^n + h (1 - theta) u_n^-
    int a = 0, b = 0;                    // body indices

    // The orthonormal tangent basis, computed rather than stored: 16 B (2D) or
    // 48 B (3D) less per contact, for a few flops and (3D) one division per use.
    std::array<Vec, Dim - 1> tangents() const { return tangentBasis<Dim>(normal); }
  };

  // Bodies: grains first, then one body per wall. For fixed grains and walls
  // the inverse mass and inertia are zero.
  std::vector<Vec> velocity;             // in: free velocities; out: end-of-step velocities
  std::vector<AngVec> angularVelocity;   // idem
  std::vector<double> invMass;           // 1 / (m + h beta) (implicit drag included)
  std::vector<double> invInertia;
  std::vector<Contact> contacts;
  double hTheta = 0.0;                   // h * theta, to predict the end-of-step gap

  // Contact law, per contact c with u the relative velocity at the end of the step:
  //  open     if gapAtTheta + hTheta u_n(P_n = 0) > 0   (predicted gap positive): P = 0
  //  otherwise 0 <= P_n  _|_  u_n - targetNormalVelocity >= 0      (Signorini + Newton)
  //           and Coulomb: |P_t| <= mu P_n, sticking (u_t = 0) or sliding against u_t.
  //  solveNlgs breaks cycles of that test: a contact that it opened three times
  //  while it carried an impulse keeps the Signorini law for the rest of the
  //  solve, so at the solution such a contact may be closed although its
  //  predicted gap with P_n = 0 is positive (the test is discontinuous in the
  //  other contacts' impulses; without the lock sweeps could cycle to the cap).
  // solveNlgs first adds the warm-start impulses to the free velocities, then sweeps.
};

template<int Dim> SolveReport solveNlgs(ContactProblem<Dim>& problem, const SolverSettings& settings);

// Plain-text dump with every double in C99 hexadecimal float notation (exact).
template<int Dim> void writeContactProblem(const ContactProblem<Dim>& problem, const std::string& path);
template<int Dim> ContactProblem<Dim> readContactProblem(const std::string& path);


}  // namespace nscd
