// SPDX-License-Identifier: GPL-3.0-or-later
#include "nscd/ContactProblem.hpp"

#include "SolverInternal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

namespace nscd {

namespace {

// Solver-side copy of a body: everything one contact update touches on one body
// sits in one cache line (3D: 8 doubles).
template<int Dim> struct SolverBody {
  VecT<Dim> v;
  AngVecT<Dim> w;
  double invMass, invInertia;
};

// Relative velocity at the contact point of b with respect to a, in local
// coordinates (normal, tangents). Rotation adds nothing to the normal part
// because the normal passes through both centres.
template<int Dim>
inline typename ContactProblem<Dim>::LocalVec relativeVelocity(const SolverBody<Dim>& A, const SolverBody<Dim>& B,
                                                               const typename ContactProblem<Dim>::Contact& c,
                                                               const std::array<VecT<Dim>, Dim - 1>& tangent,
                                                               bool withTangent) {
  typename ContactProblem<Dim>::LocalVec u;
  const VecT<Dim> dv = B.v - A.v;
  u[0] = dv.dot(c.normal);
  if (!withTangent) {
    for (int k = 1; k < Dim; ++k) u[k] = 0.0;
    return u;
  }
  if constexpr (Dim == 2) {
    // omega x (r n) = omega r t in 2D
    const double spin = c.leverB * B.w + c.leverA * A.w;
    u[1] = dv.dot(tangent[0]) - spin;
  } else {
    // u_t = dv_t - (s x n)_t with s = rB wB + rA wA; (s x n).t1 = s.t2, (s x n).t2 = -s.t1
    const Eigen::Vector3d s = c.leverB * B.w + c.leverA * A.w;
    u[1] = dv.dot(tangent[0]) - s.dot(tangent[1]);
    u[2] = dv.dot(tangent[1]) + s.dot(tangent[0]);
  }
  return u;
}

// Applies a local impulse dP: +dP on b at its contact point, -dP on a.
template<int Dim>
inline void applyImpulse(SolverBody<Dim>& A, SolverBody<Dim>& B, const typename ContactProblem<Dim>::Contact& c,
                         const std::array<VecT<Dim>, Dim - 1>& tangent,
                         const typename ContactProblem<Dim>::LocalVec& dP, bool withTangent) {
  VecT<Dim> global = dP[0] * c.normal;
  if (withTangent)
    for (int k = 1; k < Dim; ++k) global += dP[k] * tangent[k - 1];
  B.v += B.invMass * global;
  A.v -= A.invMass * global;
  if (!withTangent) return;
  if constexpr (Dim == 2) {
    // d omega = (-r n) x P / I for b and (r n) x (-P) / I for a; n x P = P_t
    B.w -= c.leverB * B.invInertia * dP[1];
    A.w -= c.leverA * A.invInertia * dP[1];
  } else {
    const Eigen::Vector3d nCrossP = dP[1] * tangent[1] - dP[2] * tangent[0];
    B.w -= (c.leverB * B.invInertia) * nCrossP;
    A.w -= (c.leverA * A.invInertia) * nCrossP;
  }
}

// Applies the local impulse sign * dP at one body's contact point: sign +1 and
// leverB for b, -1 and leverA for a. applyImpulse is the same for both bodies at
// once, in the form the sweep needs (the global impulse computed once).
template<int Dim>
inline void applyImpulseToBody(SolverBody<Dim>& body, double sign, double lever,
                               const typename ContactProblem<Dim>::Contact& c,
                               const std::array<VecT<Dim>, Dim - 1>& tangent,
                               const typename ContactProblem<Dim>::LocalVec& dP) {
  VecT<Dim> global = dP[0] * c.normal;
  for (int k = 1; k < Dim; ++k) global += dP[k] * tangent[k - 1];
  body.v += (sign * body.invMass) * global;
  if constexpr (Dim == 2) {
    body.w -= lever * body.invInertia * dP[1];
  } else {
    const Eigen::Vector3d nCrossP = dP[1] * tangent[1] - dP[2] * tangent[0];
    body.w -= (lever * body.invInertia) * nCrossP;
  }
}

}  // namespace

namespace {

// items[i] <- items[source[i]] for every i, source a permutation, in place by its
// cycles (no second copy of the contacts at the solve's peak memory).
template<class T> void gatherInPlace(std::vector<T>& items, const std::vector<int>& source) {
  std::vector<bool> done(items.size(), false);
  for (std::size_t start = 0; start < items.size(); ++start) {
    if (done[start]) continue;
    T first = items[start];
    std::size_t j = start;
    while (true) {
      done[j] = true;
      const std::size_t from = static_cast<std::size_t>(source[j]);
      if (from == start) {
        items[j] = first;
        break;
      }
      items[j] = items[from];
      j = from;
    }
  }
}

// The predicted end-of-step gap of a contact with P = 0 (ContactProblem: the law).
template<int Dim>
double gapWithoutImpulse(const ContactProblem<Dim>& p, const std::vector<SolverBody<Dim>>& bodies,
                         const typename ContactProblem<Dim>::Contact& c) {
  return c.gapAtTheta + p.hTheta * (bodies[c.b].v - bodies[c.a].v).dot(c.normal);
}

constexpr unsigned char kCyclesBeforeLock = 3;  // see the local solve
// SolverSettings::dormantContacts: a contact is dormant only if its predicted gap
// exceeds this times h theta (|v_a| + |v_b|), the distance its bodies' own speeds
// would close in the step. Why a margin: a contact that joins costs sweeps (3D,
// N = 1e5 deposit problem replayed: with 0.5, 304 joined and the solve took 134
// sweeps against 77 with every contact swept; with 2, 5 joined, 82 sweeps); too
// large a one leaves little dormant (2D window N = 1e3, margin 2: as many local
// solves as with every contact swept). Numbers in benchmarks/dryDeposit/README.md.
constexpr double kDormantMargin = 0.5;

// The NLGS proper: sweeps the contacts of p against the bodies until the stopping
// test (SolverSettings) or the sweep cap. Contacts [0, nSwept) take part from the
// start and [nSwept, size) are dormant (SolverSettings::dormantContacts): after
// sweeps 1, 2, 4, 8, ... and when the stopping test is met, every dormant contact
// that the current velocities close joins the sweeps (then the solve goes on). It
// is moved to the end of the swept range, into the tail: a block of its own, with
// its own Nesterov sequence, never quiet. order (the contacts' original positions,
// if not empty) moves alike. Sets the report's sweeps, local solves, residual and converged.
template<int Dim>
void sweepContacts(ContactProblem<Dim>& p, const int nSwept, std::vector<SolverBody<Dim>>& bodies,
                   std::vector<int>& order,
                   const SolverSettings& settings, SolveReport& report) {
  using LocalVec = typename ContactProblem<Dim>::LocalVec;
  const double omega = settings.relaxation;
  const int nContacts = static_cast<int>(p.contacts.size());
  const int nBodies = static_cast<int>(bodies.size());
  report.converged = nContacts == 0;
  if (report.converged) return;
  // the local solve's cycle-lock counters; a dormant contact's are 0 until it joins
  std::vector<unsigned char> openedWithImpulse(nContacts, 0);
  const int maxSweeps = settings.maxIterations;
  const bool nesterov = settings.acceleration == SolverSettings::Acceleration::nesterov;
  std::vector<LocalVec> previousImpulse;
  struct BodyVelocity {  // what Nesterov extrapolates: 48 instead of 64 B per body (3D)
    VecT<Dim> v;
    AngVecT<Dim> w;
  };
  // Nesterov's blocks (SolverSettings::nesterovBlockContacts): runs of consecutive
  // contacts, each with its own sequence and restart test.
  constexpr int kAutomaticBlockContacts = Dim == 2 ? 2048 : 0;  // see SolverSettings
  const int requestedBlock =
      settings.nesterovBlockContacts < 0 ? kAutomaticBlockContacts : settings.nesterovBlockContacts;
  const int blockSize = requestedBlock > 0 ? std::min(requestedBlock, nSwept) : nSwept;
  constexpr double kAutomaticRestartFactor = Dim == 2 ? 2.0 : 1.4;  // see SolverSettings
  const double restartFactor = settings.restartFactor > 0.0 ? settings.restartFactor : kAutomaticRestartFactor;
  const int nBlocks = nSwept > 0 ? (nSwept + blockSize - 1) / blockSize : 0;
  auto blockEnd = [&](int blk) { return std::min(nSwept, (blk + 1) * blockSize); };
  const int tail = nBlocks;  // the block of the joined contacts, [nSwept, tailEnd)
  int tailEnd = nSwept;
  // Only the movable bodies that some contact touches change during the solve, so
  // only they are extrapolated: while the first layers land, most grains of a
  // deposit have no contact, and a pass over all bodies every sweep cost more than
  // the contacts' updates. A body is extrapolated with the factor of its home block,
  // the block of its first contact (movedBodies[movedBegin[blk] .. movedBegin[blk + 1]]).
  // The velocities are affine in the impulses, so a contact of another block adds
  // its impulse step times the difference of the two blocks' factors to that body:
  // crossContacts lists those contacts and the home blocks of their bodies.
  std::vector<int> movedBodies, movedBegin(nBlocks + 2, 0);  // the tail's last
  struct CrossContact {
    int contact, block;
    int homeA, homeB;  // the home blocks of a and b; -1 where it is the contact's own block
  };
  std::vector<CrossContact> crossContacts;
  std::vector<BodyVelocity> previousBodies;
  constexpr int kUntouched = -1;
  std::vector<int> homeBlock;
  if (nesterov) {
    previousImpulse.resize(nContacts);
    for (int k = 0; k < nSwept; ++k) previousImpulse[k] = p.contacts[k].impulse;
    homeBlock.assign(nBodies, kUntouched);
    for (int blk = 0; blk < nBlocks; ++blk)
      for (int k = blk * blockSize; k < blockEnd(blk); ++k)
        for (const int body : {p.contacts[k].a, p.contacts[k].b})
          if (homeBlock[body] == kUntouched && (bodies[body].invMass > 0.0 || bodies[body].invInertia > 0.0))
            homeBlock[body] = blk;
    for (int k = 0; k < nBodies; ++k)
      if (homeBlock[k] != kUntouched) ++movedBegin[homeBlock[k] + 1];
    for (int blk = 0; blk < nBlocks; ++blk) movedBegin[blk + 1] += movedBegin[blk];
    movedBegin[nBlocks + 1] = movedBegin[nBlocks];
    movedBodies.resize(movedBegin[nBlocks]);
    std::vector<int> fill(movedBegin.begin(), movedBegin.end() - 1);
    for (int k = 0; k < nBodies; ++k)
      if (homeBlock[k] != kUntouched) movedBodies[fill[homeBlock[k]]++] = k;
    for (int blk = 0; blk < nBlocks; ++blk)
      for (int k = blk * blockSize; k < blockEnd(blk); ++k) {
        auto other = [&](int body) {
          return homeBlock[body] == kUntouched || homeBlock[body] == blk ? -1 : homeBlock[body];
        };
        const int homeA = other(p.contacts[k].a), homeB = other(p.contacts[k].b);
        if (homeA >= 0 || homeB >= 0) crossContacts.push_back(CrossContact{k, blk, homeA, homeB});
      }
    previousBodies.reserve(movedBodies.size());
    for (int k : movedBodies) previousBodies.push_back(BodyVelocity{bodies[k].v, bodies[k].w});
  }
  struct NesterovBlock {
    double t = 1.0;
    double smallestChange = std::numeric_limits<double>::infinity();  // since the last restart
    double beta = 0.0;        // factor of the last extrapolation
    double changeNorm = 0.0;  // of the current sweep
  };
  std::vector<NesterovBlock> blocks(nesterov ? nBlocks + 1 : 0);  // and the tail
  bool extrapolateImpulses = false;  // the impulses' step is pending (see the sweep)
  // SolverSettings::quietBlockRevisit: quiet[blk] after a sweep in which the block
  // converged on its own; swept[blk] whether the current sweep visits it.
  const int revisit = nBlocks > 1 ? std::max(0, settings.quietBlockRevisit) : 0;
  // every block is swept on these; the others skip the quiet blocks
  auto fullSweep = [&](int iter) { return revisit == 0 || iter % revisit == 0 || iter == maxSweeps; };
  std::vector<unsigned char> quiet(nBlocks + 1, 0), swept(nBlocks + 1, 1);
  // the dormant contacts that the current velocities close join the tail
  auto joinDormant = [&] {
    bool joined = false;
    for (int k = tailEnd; k < nContacts; ++k) {
      const auto& c = p.contacts[k];
      if (gapWithoutImpulse(p, bodies, c) > 0.0) continue;
      std::swap(p.contacts[k], p.contacts[tailEnd]);
      if (!order.empty()) std::swap(order[k], order[tailEnd]);
      if (nesterov) {
        // as at the start: a movable body without a home gets the tail's, and the
        // contact corrects the bodies homed elsewhere; its step starts from here
        const auto& joining = p.contacts[tailEnd];
        previousImpulse[tailEnd] = joining.impulse;  // zero
        for (const int body : {joining.a, joining.b})
          if (homeBlock[body] == kUntouched && (bodies[body].invMass > 0.0 || bodies[body].invInertia > 0.0)) {
            homeBlock[body] = tail;
            movedBodies.push_back(body);
            previousBodies.push_back(BodyVelocity{bodies[body].v, bodies[body].w});
            ++movedBegin[tail + 1];
          }
        auto other = [&](int body) {
          return homeBlock[body] == kUntouched || homeBlock[body] == tail ? -1 : homeBlock[body];
        };
        const int homeA = other(joining.a), homeB = other(joining.b);
        if (homeA >= 0 || homeB >= 0) crossContacts.push_back(CrossContact{tailEnd, tail, homeA, homeB});
      }
      ++tailEnd;
      ++report.dormantJoined;
      joined = true;
    }
    return joined;
  };
  // SolverSettings: the round-off floor of the stopping test, over every contact
  // (the dormant ones too: a floor, not a measure)
  double roundOffFloor = 0.0;
  {
    constexpr double kRoundOff = 64.0 * std::numeric_limits<double>::epsilon();
    auto speed = [&](int body, double lever) {
      if constexpr (Dim == 2) return bodies[body].v.norm() + lever * std::abs(bodies[body].w);
      else return bodies[body].v.norm() + lever * bodies[body].w.norm();
    };
    for (const auto& c : p.contacts) {
      const double s = kRoundOff * (speed(c.a, c.leverA) + speed(c.b, c.leverB));
      roundOffFloor += s * s / c.wn;
    }
  }
  const double roundOffFloorPerContact = roundOffFloor / nContacts;
  for (int iter = 1; iter <= maxSweeps; ++iter) {
    double changeNorm = 0.0, impulseNorm = 0.0;
    double largestStatusChange = 0.0;  // weighted change of a contact that opened or closed
    int closed = 0;
    const bool full = fullSweep(iter);
    bool everyBlockSwept = true;  // also on other sweeps while no block is quiet (a problem solved in a few sweeps)
    const bool backward = settings.sweepOrder == SolverSettings::SweepOrder::backward ||
                          (settings.sweepOrder == SolverSettings::SweepOrder::symmetric && iter % 2 == 0);
    for (int blockVisit = 0; blockVisit <= nBlocks; ++blockVisit) {
      const int blk = backward ? nBlocks - blockVisit : blockVisit;
      swept[blk] = full || !quiet[blk];
      everyBlockSwept = everyBlockSwept && swept[blk];
      if (!swept[blk]) continue;
      const int first = blk == tail ? nSwept : blk * blockSize;
      const int count = (blk == tail ? tailEnd : blockEnd(blk)) - first;
      report.contactUpdates += count;
      const double beta = nesterov ? blocks[blk].beta : 0.0;
      double blockChange = 0.0, blockImpulseNorm = 0.0;
      bool blockStatusChanged = false;
      for (int visit = 0; visit < count; ++visit) {
        const int k = first + (backward ? count - 1 - visit : visit);
        auto& c = p.contacts[k];
        if (extrapolateImpulses) {
          // Nesterov's step for this contact's impulse, taken here rather than in a
          // pass of its own after the last sweep: the local solve reads no other
          // contact's impulse, so the arithmetic is the same, and the contacts are
          // streamed through the cache once per sweep instead of twice.
          const LocalVec current = c.impulse;
          c.impulse = current + beta * (current - previousImpulse[k]);
          previousImpulse[k] = current;
        }
        const bool frictional = c.friction > 0.0;
        SolverBody<Dim>& A = bodies[c.a];
        SolverBody<Dim>& B = bodies[c.b];
        // velocity this contact would see without its own impulse; the normal part
        // first: an open contact without a tangential impulse needs nothing else
        // (no tangent basis, no spin), and while layers land most contacts are open
        LocalVec uFree = relativeVelocity(A, B, c, {}, false);
        uFree[0] -= c.wn * c.impulse[0];

        LocalVec local = LocalVec::Zero();
        // The predicted-gap test is discontinuous in the other contacts' impulses, and
        // NLGS can cycle on it: in a 3D deposit (N = 1e5) a grain between a neighbour
        // and the floor 3 um away switched the two contacts on and off in turn, every
        // sweep, up to the sweep cap, in 5 of 60 steps. So a contact that the test has
        // opened kCyclesBeforeLock times while it carried an impulse keeps the
        // Signorini law for the rest of the solve (its impulse can still go to zero).
        const bool predictedClosed = c.gapAtTheta + p.hTheta * uFree[0] <= 0.0;
        if (!predictedClosed && c.impulse[0] > 0.0 && openedWithImpulse[k] < kCyclesBeforeLock) ++openedWithImpulse[k];
        const bool signorini = predictedClosed || openedWithImpulse[k] >= kCyclesBeforeLock;
        // W is diag(wn, wt, wt): the normal part decouples, then Coulomb in closed form
        if (signorini) local[0] = std::max(0.0, (c.targetNormalVelocity - uFree[0]) * (1.0 / c.wn));
        // In 2D the tangential part is a few products and a clamp, done for every frictional
        // contact (open ones get 0): cheaper in a large problem than the branches that would
        // skip it, whose outcome (open or closed, stick or slide) the branch predictor does
        // not learn over 1e5 contacts (2D N = 1e5 replay: 26.4 -> 23.1 ns per update; 1e3:
        // 18.1 -> 18.5). Friction is the same for most contacts of a scene, so that test
        // is predicted. In 3D the basis and the cone's square root are not cheap.
        bool tangential = frictional && (Dim == 2 || local[0] > 0.0);
        for (int d = 1; d < Dim; ++d) tangential = tangential || c.impulse[d] != 0.0;
        std::array<VecT<Dim>, Dim - 1> tangent;
        if (tangential) {
          tangent = c.tangents();
          const LocalVec u = relativeVelocity(A, B, c, tangent, true);
          for (int d = 1; d < Dim; ++d) uFree[d] = u[d] - c.wt * c.impulse[d];
        }
        if constexpr (Dim == 2) {
          // stick, or slide against u_t: a clamp (0 when open)
          const double limit = c.friction * local[0];
          if (frictional) local[1] = std::clamp(-uFree[1] * (1.0 / c.wt), -limit, limit);
        } else if (frictional && local[0] > 0.0) {
          double tangentNorm2 = 0.0;
          for (int d = 1; d < Dim; ++d) {
            local[d] = -uFree[d] * (1.0 / c.wt);  // sticking trial
            tangentNorm2 += local[d] * local[d];
          }
          const double limit = c.friction * local[0];
          // A branch, unlike 2D's clamp: the square root and division on every closed
          // contact cost more in a small problem (N = 1e3 replays: 17 -> 21-29 ns per
          // update) than the mispredictions they save in a large one (1e5: 30 -> 28).
          if (tangentNorm2 > limit * limit) {
            const double scale = limit / std::sqrt(tangentNorm2);  // slide against u_t
            for (int d = 1; d < Dim; ++d) local[d] *= scale;
          }
        }
        if (omega != 1.0) local = omega * local + (1.0 - omega) * c.impulse;
        const LocalVec dP = local - c.impulse;
        const bool statusChanges = (local[0] > 0.0) != (c.impulse[0] > 0.0);
        closed += local[0] > 0.0;
        // While layers land, most contacts are open (within the alert distance but
        // apart at the end of the step) and stay at P = 0 sweep after sweep; leaving
        // their bodies alone then saves ~15 % of a sweep (dry deposit, 78 % open), and
        // the result is the same since only a zero would have been added.
        if ((dP.array() != 0.0).any()) applyImpulse(A, B, c, tangent, dP, tangential);
        c.impulse = local;

        double change = c.wn * dP[0] * dP[0], size = c.wn * local[0] * local[0];
        for (int d = 1; d < Dim; ++d) {
          change += c.wt * dP[d] * dP[d];
          size += c.wt * local[d] * local[d];
        }
        changeNorm += change;
        blockChange += change;
        impulseNorm += size;
        blockImpulseNorm += size;
        blockStatusChanged = blockStatusChanged || statusChanges;
        if (statusChanges) largestStatusChange = std::max(largestStatusChange, change);
      }
      if (nesterov) blocks[blk].changeNorm = blockChange;
      quiet[blk] = revisit > 0 && blk != tail && !blockStatusChanged &&
                   blockChange <= settings.tolerance * settings.tolerance * blockImpulseNorm;
    }
    ++report.iterations;
    report.residual = impulseNorm > 0.0 ? std::sqrt(changeNorm / impulseNorm) : (changeNorm > 0.0 ? 1.0 : 0.0);
    // the guard (SolverSettings): a contact that opened or closed by more than the
    // tolerance of a typical closed contact's impulse
    const double typicalSize = impulseNorm / std::max(1, closed);
    const bool statusChanged =
        largestStatusChange > settings.tolerance * settings.tolerance * typicalSize + roundOffFloorPerContact;
    // dormant contacts join before this sweep's extrapolation, while the bodies are
    // those of the impulses
    const bool withinTolerance = report.residual <= settings.tolerance ||
                                 changeNorm <= settings.tolerance * settings.tolerance * impulseNorm + roundOffFloor;
    const bool stop = everyBlockSwept && withinTolerance && !statusChanged;
    const bool joined = (stop || (iter & (iter - 1)) == 0) && joinDormant();
    if (stop && !joined) {
      report.converged = true;
      break;
    }
    if (nesterov) {
      const bool nextFull = fullSweep(iter + 1);
      for (int blk = 0; blk <= nBlocks; ++blk) {  // the tail too
        NesterovBlock& block = blocks[blk];
        block.beta = 0.0;
        const bool sweptNext = nextFull || !quiet[blk];
        if (!swept[blk] || !sweptNext) {
          // No step this sweep, or none in the next: no extrapolation (its impulses
          // are extrapolated only when it is swept, its bodies after every sweep),
          // and a fresh sequence when it is swept again.
          block.t = 1.0;
          block.smallestChange = std::numeric_limits<double>::infinity();
          continue;
        }
        // SolverSettings::restartFactor (changeNorm is a square)
        if (block.changeNorm > restartFactor * restartFactor * block.smallestChange) {
          block.t = 1.0;  // restart
          block.smallestChange = block.changeNorm;
        } else {
          const double tNext = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * block.t * block.t));
          block.beta = (block.t - 1.0) / tNext;
          block.t = tNext;
          block.smallestChange = std::min(block.smallestChange, block.changeNorm);
        }
      }
      extrapolateImpulses = true;  // with these factors, in the next sweep
      for (int blk = 0; blk <= nBlocks; ++blk) {
        const double beta = blocks[blk].beta;
        for (int m = movedBegin[blk]; m < movedBegin[blk + 1]; ++m) {
          SolverBody<Dim>& b = bodies[movedBodies[m]];
          const VecT<Dim> v = b.v;
          const AngVecT<Dim> w = b.w;
          b.v = v + beta * (v - previousBodies[m].v);
          b.w = w + beta * (w - previousBodies[m].w);
          previousBodies[m].v = v;
          previousBodies[m].w = w;
        }
      }
      // a body's contacts of other blocks than its home: the difference of the factors
      for (const CrossContact& cross : crossContacts) {
        if (!swept[cross.block]) continue;  // its impulse did not move in this sweep
        const double beta = blocks[cross.block].beta;
        const double differenceA = cross.homeA >= 0 ? beta - blocks[cross.homeA].beta : 0.0;
        const double differenceB = cross.homeB >= 0 ? beta - blocks[cross.homeB].beta : 0.0;
        const auto& c = p.contacts[cross.contact];
        const LocalVec step = c.impulse - previousImpulse[cross.contact];
        if ((differenceA == 0.0 && differenceB == 0.0) || (step.array() == 0.0).all()) continue;
        const std::array<VecT<Dim>, Dim - 1> tangent = c.tangents();
        if (differenceA != 0.0) {
          applyImpulseToBody(bodies[c.a], -1.0, c.leverA, c, tangent, LocalVec(differenceA * step));
        }
        if (differenceB != 0.0) {
          applyImpulseToBody(bodies[c.b], 1.0, c.leverB, c, tangent, LocalVec(differenceB * step));
        }
      }
    }
  }
  if (nesterov && !report.converged) {
    // the last sweep's output, not the extrapolated point (the impulses are still
    // that output: their step is taken in the next sweep)
    for (std::size_t m = 0; m < movedBodies.size(); ++m) {
      bodies[movedBodies[m]].v = previousBodies[m].v;
      bodies[movedBodies[m]].w = previousBodies[m].w;
    }
  }
}

// releaseInputs: see detail::solveNlgsReleasingInputs
template<int Dim> SolveReport solve(ContactProblem<Dim>& p, const SolverSettings& settings, bool releaseInputs) {
  SolveReport report;

  const int nBodies = static_cast<int>(p.velocity.size());
  std::vector<SolverBody<Dim>> bodies(nBodies);
  for (int k = 0; k < nBodies; ++k)
    bodies[k] = SolverBody<Dim>{p.velocity[k], p.angularVelocity[k], p.invMass[k], p.invInertia[k]};
  if (releaseInputs) {
    std::vector<VecT<Dim>>().swap(p.velocity);
    std::vector<AngVecT<Dim>>().swap(p.angularVelocity);
    std::vector<double>().swap(p.invMass);
    std::vector<double>().swap(p.invInertia);
  }
  auto copyBack = [&] {
    if (releaseInputs) {
      p.velocity.resize(nBodies);
      p.angularVelocity.resize(nBodies);
    }
    for (int k = 0; k < nBodies; ++k) {
      p.velocity[k] = bodies[k].v;
      p.angularVelocity[k] = bodies[k].w;
    }
  };
  for (const auto& c : p.contacts) applyImpulse(bodies[c.a], bodies[c.b], c, c.tangents(), c.impulse, c.friction > 0.0);

  const int nContacts = static_cast<int>(p.contacts.size());
  std::vector<int> order;  // order[i]: the original position of the contact at i during the sweeps
  int nSwept = nContacts;
  using Dormancy = SolverSettings::DormantContacts;
  const bool dormancy = settings.dormantContacts == Dormancy::on ||
                        (settings.dormantContacts == Dormancy::automatic && Dim == 2);
  if (dormancy) {
    // SolverSettings::dormantContacts: the contacts that take part move, in their
    // order, before the dormant ones for the sweeps, and all go back after.
    std::vector<unsigned char> takesPart(nContacts);
    nSwept = 0;
    for (int k = 0; k < nContacts; ++k) {
      const auto& c = p.contacts[k];
      const double margin = kDormantMargin * p.hTheta * (bodies[c.a].v.norm() + bodies[c.b].v.norm());
      takesPart[k] = (c.impulse.array() != 0.0).any() || gapWithoutImpulse(p, bodies, c) <= margin;
      nSwept += takesPart[k];
    }
    order.resize(nContacts);
    for (int k = 0, swept = 0, dormant = nSwept; k < nContacts; ++k) order[takesPart[k] ? swept++ : dormant++] = k;
    gatherInPlace(p.contacts, order);
  }
  sweepContacts(p, nSwept, bodies, order, settings, report);
  if (!order.empty()) {
    // back to the problem's order: a gather by the inverse permutation, made once the
    // sweeps have freed their arrays (4 B per contact, less than Nesterov's 16 B)
    std::vector<int> inverse(nContacts);
    for (int i = 0; i < nContacts; ++i) inverse[order[i]] = i;
    gatherInPlace(p.contacts, inverse);
  }
  for (const auto& c : p.contacts) report.activeContacts += c.impulse[0] > 0.0;
  copyBack();
  return report;
}

}  // namespace

template<int Dim> SolveReport solveNlgs(ContactProblem<Dim>& p, const SolverSettings& settings) {
  return solve(p, settings, false);
}

template<int Dim>
SolveReport detail::solveNlgsReleasingInputs(ContactProblem<Dim>& p, const SolverSettings& settings) {
  return solve(p, settings, true);
}

// ---------------------------------------------------------------------------- dump / replay

namespace {

void putDouble(std::ostream& os, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " %a", x);
  os << buffer;
}

class TokenReader {
 public:
  explicit TokenReader(const std::string& path) : in_(path) {
    if (!in_) throw InputError("cannot open contact problem file '" + path + "'");
  }
  std::string word() {
    std::string w;
    while (true) {
      if (!(in_ >> w)) throw InputError("contact problem file ended early");
      if (w[0] != '#') return w;
      std::string restOfLine;
      std::getline(in_, restOfLine);
    }
  }
  void expect(const std::string& keyword) {
    const std::string w = word();
    if (w != keyword) throw InputError("contact problem file: expected '" + keyword + "', found '" + w + "'");
  }
  double real() {
    const std::string w = word();
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);  // strtod reads hexadecimal floats exactly
    if (end == w.c_str() || *end != '\0') throw InputError("contact problem file: bad number '" + w + "'");
    return x;
  }
  long integer() {
    const std::string w = word();
    char* end = nullptr;
    const long x = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end != '\0') throw InputError("contact problem file: bad integer '" + w + "'");
    return x;
  }

 private:
  std::ifstream in_;
};

template<int Dim> void putAngular(std::ostream& os, const AngVecT<Dim>& w) {
  if constexpr (Dim == 2) putDouble(os, w);
  else for (int d = 0; d < 3; ++d) putDouble(os, w[d]);
}

template<int Dim> AngVecT<Dim> getAngular(TokenReader& in) {
  if constexpr (Dim == 2) return in.real();
  else {
    Eigen::Vector3d w;
    for (int d = 0; d < 3; ++d) w[d] = in.real();
    return w;
  }
}

template<class V> void putVec(std::ostream& os, const V& v) {
  for (int d = 0; d < v.size(); ++d) putDouble(os, v[d]);
}

template<class V> V getVec(TokenReader& in) {
  V v;
  for (int d = 0; d < v.size(); ++d) v[d] = in.real();
  return v;
}

}  // namespace

template<int Dim> void writeContactProblem(const ContactProblem<Dim>& p, const std::string& path) {
  std::ofstream os(path);
  if (!os) throw InputError("cannot write contact problem file '" + path + "'");
  os << "nscdContactProblem 1\ndim " << Dim << "\nhTheta";
  putDouble(os, p.hTheta);
  os << "\nbodies " << p.velocity.size() << "\n";
  os << "# velocity[" << Dim << "] angularVelocity[" << (Dim == 2 ? 1 : 3) << "] invMass invInertia\n";
  for (std::size_t k = 0; k < p.velocity.size(); ++k) {
    putVec(os, p.velocity[k]);
    putAngular<Dim>(os, p.angularVelocity[k]);
    putDouble(os, p.invMass[k]);
    putDouble(os, p.invInertia[k]);
    os << "\n";
  }
  os << "contacts " << p.contacts.size() << "\n";
  os << "# a b normal[" << Dim << "] tangents[" << Dim * (Dim - 1)
     << "] leverA leverB wn wt friction targetNormalVelocity gapAtTheta impulse[" << Dim << "]\n";
  for (const auto& c : p.contacts) {
    os << c.a << " " << c.b;
    putVec(os, c.normal);
    for (const auto& t : c.tangents()) putVec(os, t);
    for (double x : {c.leverA, c.leverB, c.wn, c.wt, c.friction, c.targetNormalVelocity, c.gapAtTheta})
      putDouble(os, x);
    putVec(os, c.impulse);
    os << "\n";
  }
  if (!os) throw InputError("error while writing contact problem file '" + path + "'");
}

template<int Dim> ContactProblem<Dim> readContactProblem(const std::string& path) {
  using Vec = VecT<Dim>;
  TokenReader in(path);
  in.expect("nscdContactProblem");
  if (in.integer() != 1) throw InputError("contact problem file '" + path + "': unsupported version");
  in.expect("dim");
  if (in.integer() != Dim) throw InputError("contact problem file '" + path + "': wrong dimension");
  ContactProblem<Dim> p;
  in.expect("hTheta");
  p.hTheta = in.real();
  in.expect("bodies");
  const long nBodies = in.integer();
  if (nBodies < 0) throw InputError("contact problem file: negative body count");
  for (long k = 0; k < nBodies; ++k) {
    p.velocity.push_back(getVec<Vec>(in));
    p.angularVelocity.push_back(getAngular<Dim>(in));
    p.invMass.push_back(in.real());
    p.invInertia.push_back(in.real());
  }
  in.expect("contacts");
  const long nContacts = in.integer();
  if (nContacts < 0) throw InputError("contact problem file: negative contact count");
  for (long k = 0; k < nContacts; ++k) {
    typename ContactProblem<Dim>::Contact c;
    c.a = static_cast<int>(in.integer());
    c.b = static_cast<int>(in.integer());
    if (c.a < 0 || c.a >= nBodies || c.b < 0 || c.b >= nBodies)
      throw InputError("contact problem file: contact " + std::to_string(k) + " refers to an unknown body");
    c.normal = getVec<Vec>(in);
    // the file lists the tangents (format 1); the solver uses tangentBasis(normal),
    // which is what every writer of this format has used
    const std::array<Vec, Dim - 1> basis = tangentBasis<Dim>(c.normal);
    for (int d = 0; d < Dim - 1; ++d)
      if ((getVec<Vec>(in) - basis[d]).norm() > 1e-12)
        throw InputError("contact problem file '" + path + "': the tangents of contact " + std::to_string(k) +
                         " are not tangentBasis(normal)");
    c.leverA = in.real();
    c.leverB = in.real();
    c.wn = in.real();
    c.wt = in.real();
    c.friction = in.real();
    c.targetNormalVelocity = in.real();
    c.gapAtTheta = in.real();
    c.impulse = getVec<typename ContactProblem<Dim>::LocalVec>(in);
    p.contacts.push_back(c);
  }
  return p;
}

template SolveReport solveNlgs<2>(ContactProblem<2>&, const SolverSettings&);
template SolveReport solveNlgs<3>(ContactProblem<3>&, const SolverSettings&);
template SolveReport detail::solveNlgsReleasingInputs<2>(ContactProblem<2>&, const SolverSettings&);
template SolveReport detail::solveNlgsReleasingInputs<3>(ContactProblem<3>&, const SolverSettings&);
template void writeContactProblem<2>(const ContactProblem<2>&, const std::string&);
template void writeContactProblem<3>(const ContactProblem<3>&, const std::string&);
template ContactProblem<2> readContactProblem<2>(const std::string&);
template ContactProblem<3> readContactProblem<3>(const std::string&);

}  // namespace nscd
