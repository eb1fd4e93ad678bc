// SPDX-License-Identifier: GPL-3.0-or-later
#include "nscd/System.hpp"

#include "Memory.hpp"
#include "PairCandidates.hpp"
#include "SolverInternal.hpp"
#include "SpatialOrder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nscd {

namespace {

using detail::freeVector;
using detail::kReleaseThreshold;

// after a neighbour-list rebuild (see Memory.hpp)
void releaseFreedHeapPages(std::size_t freedBytes) {
#if defined(__GLIBC__)
  if (freedBytes >= kReleaseThreshold) malloc_trim(0);
#else
  (void)freedBytes;
#endif
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The frictionless position projection (StepSettings::penetrationTolerance): grain
// corrections that close the predicted end-of-step overlaps, by Gauss-Seidel on the
// contacts' projection multipliers (dual coordinate ascent on the mass-weighted
// least correction), until no contact is off by more than `bound` x the smaller
// radius: overlapping by more, or held apart by more with a multiplier. Only the
// contacts that need it are visited, in passes in the contacts' order: the first
// holds the overlaps beyond the bound, and a grain the projection moves puts its
// contacts back in the current pass (if they come later) or the next. A sweep over
// every contact per pass made one deep overlap cost every contact as many times as
// that overlap needed passes (the 2D deposit window at N = 1e5: 72 passes in the 54
// steps that project, ~7 % of the step). Returns the number of passes; `visits`
// counts the contacts looked at, over the passes.
template<int Dim>
int projectPositions(const std::vector<typename ContactProblem<Dim>::Contact>& contacts,
                     const std::vector<double>& gapEnd, const Grains<Dim>& grains, double bound, int maxPasses,
                     std::vector<VecT<Dim>>& correction, long& visits) {
  const int n = static_cast<int>(grains.radius.size());
  const int nContacts = static_cast<int>(contacts.size());
  auto movable = [&](int body) { return body < n && !grains.fixed[body]; };
  auto allowed = [&](const typename ContactProblem<Dim>::Contact& c) {
    return bound * std::min(grains.radius[c.a], c.b < n ? grains.radius[c.b] : grains.radius[c.a]);
  };
  // the contacts of each movable grain
  std::vector<int> begin(n + 1, 0);
  for (const auto& c : contacts)
    for (int body : {c.a, c.b})
      if (movable(body)) ++begin[body + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<int> ofGrain(begin[n]);
  {
    std::vector<int> cursor(begin.begin(), begin.end() - 1);
    for (int ic = 0; ic < nContacts; ++ic)
      for (int body : {contacts[ic].a, contacts[ic].b})
        if (movable(body)) ofGrain[cursor[body]++] = ic;
  }
  std::vector<double> lambda(nContacts, 0.0);
  std::vector<unsigned char> queued(nContacts, 0);
  std::vector<int> pass, next;  // pass: a min-heap of contact indices
  for (int ic = 0; ic < nContacts; ++ic)
    if (gapEnd[ic] < -allowed(contacts[ic])) {
      next.push_back(ic);
      queued[ic] = 1;
    }
  int passes = 0;
  while (!next.empty() && passes < maxPasses) {
    ++passes;
    pass.swap(next);
    std::make_heap(pass.begin(), pass.end(), std::greater<int>());
    while (!pass.empty()) {
      std::pop_heap(pass.begin(), pass.end(), std::greater<int>());
      const int ic = pass.back();
      pass.pop_back();
      queued[ic] = 0;
      ++visits;
      const auto& c = contacts[ic];
      const double g = gapEnd[ic] + (correction[c.b] - correction[c.a]).dot(c.normal);
      const double limit = allowed(c);
      if (!(g < -limit || (lambda[ic] > 0.0 && g > limit))) continue;
      const double invA = movable(c.a) ? 1.0 / grains.mass[c.a] : 0.0;
      const double invB = movable(c.b) ? 1.0 / grains.mass[c.b] : 0.0;
      const double newLambda = std::max(0.0, lambda[ic] - g / (invA + invB));
      const double dLambda = newLambda - lambda[ic];
      lambda[ic] = newLambda;
      correction[c.b] += (invB * dLambda) * c.normal;
      correction[c.a] -= (invA * dLambda) * c.normal;
      for (int body : {c.a, c.b}) {
        if (!movable(body)) continue;
        for (int m = begin[body]; m < begin[body + 1]; ++m) {
          const int other = ofGrain[m];
          if (other == ic || queued[other]) continue;  // ic itself is now within the bound
          queued[other] = 1;
          if (other > ic) {
            pass.push_back(other);
            std::push_heap(pass.begin(), pass.end(), std::greater<int>());
          } else {
            next.push_back(other);
          }
        }
      }
    }
  }
  return passes;
}

template<int Dim> bool finiteAngular(const AngVecT<Dim>& w) {
  if constexpr (Dim == 2) return std::isfinite(w);
  else return w.allFinite();
}

std::string grainName(int id) { return "grain " + std::to_string(id); }

// Lengths and other small numbers in messages: std::to_string's fixed six
// decimals would print 4e-7 m as 0.000000
std::string formatNumber(double x) {
  std::ostringstream s;
  s << std::setprecision(4) << x;
  return s.str();
}

// Periodic image shifts (each in [-512, 511]) packed into one int whose order is
// the lexicographic order of the shifts (axis 0 most significant).
template<int Dim> int packImage(const std::array<int, Dim>& image) {
  int packed = 0;
  for (int d = 0; d < Dim; ++d) packed = (packed << 10) | (image[d] + 512);
  return packed;
}

template<int Dim> std::array<int, Dim> unpackImage(int packed) {
  std::array<int, Dim> image{};
  for (int d = Dim - 1; d >= 0; --d) {
    image[d] = (packed & 1023) - 512;
    packed >>= 10;
  }
  return image;
}

}  // namespace

template<int Dim> System<Dim>::System(const StepSettings& settings) : settings_(settings) {}
template<int Dim> System<Dim>::~System() = default;

template<int Dim> const char* System<Dim>::neighbourSearchBackend() {
  return detail::PairCandidates<Dim>::backend();
}

template<int Dim> void System<Dim>::checkId(int id, const char* what) const {
  if (id < 0 || id >= static_cast<int>(indexOfId_.size()))
    throw InputError(std::string(what) + ": unknown grain id " + std::to_string(id) + " (" +
                     std::to_string(indexOfId_.size()) + " grains)");
}

template<int Dim> int System<Dim>::indexOf(int id) const {
  checkId(id, "indexOf");
  return indexOfId_[id];
}

template<int Dim> void System<Dim>::wrapPeriodic(Vec& x) const {
  for (int d = 0; d < Dim; ++d)
    if (periodicity_.periodic[d]) {
      const double lo = periodicity_.lo[d], period = periodicity_.hi[d] - lo;
      x[d] -= std::floor((x[d] - lo) / period) * period;
      if (x[d] >= periodicity_.hi[d]) x[d] = lo;  // round-off at the upper face
    }
}

template<int Dim> void System<Dim>::resetSearch() { pairSearch_.reset(); }

template<int Dim>
int System<Dim>::addGrain(const Vec& position, double radius, int material, const Vec& velocity,
                          const AngVec& angularVelocity, bool fixed) {
  const int id = static_cast<int>(indexOfId_.size());
  const std::string name = grainName(id);
  if (!position.allFinite()) throw InputError(name + ": position is not finite");
  if (!velocity.allFinite()) throw InputError(name + ": velocity is not finite");
  if (!finiteAngular<Dim>(angularVelocity)) throw InputError(name + ": angular velocity is not finite");
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(name + ": radius must be positive and finite, got " + formatNumber(radius));
  if (!materials_.valid(material))
    throw InputError(name + ": unknown material id " + std::to_string(material) + " (" +
                     std::to_string(materials_.size()) + " materials defined)");
  const double mass = materials_.density(material) * grainVolume<Dim>(radius);
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InputError(name + ": mass is not positive and finite (radius " + formatNumber(radius) + ")");
  Vec x = position;
  wrapPeriodic(x);
  grains_.position.push_back(x);
  grains_.velocity.push_back(velocity);
  grains_.angularVelocity.push_back(angularVelocity);
  grains_.radius.push_back(radius);
  grains_.mass.push_back(mass);
  grains_.inertia.push_back(grainInertia<Dim>(mass, radius));
  grains_.material.push_back(material);
  grains_.fixed.push_back(fixed ? 1 : 0);
  grains_.stableId.push_back(id);
  if (!grains_.externalForce.empty()) {
    grains_.externalForce.push_back(Vec::Zero());
    grains_.externalTorque.push_back(DimTraits<Dim>::zeroAngular());
  }
  if (!grains_.dragCoefficient.empty()) {
    grains_.dragCoefficient.push_back(0.0);
    grains_.fluidVelocity.push_back(Vec::Zero());
    grains_.rotationalDragCoefficient.push_back(0.0);
    grains_.fluidAngularVelocity.push_back(DimTraits<Dim>::zeroAngular());
  }
  indexOfId_.push_back(grains_.size() - 1);
  uncheckedGrains_ = true;
  orderVersion_ = ++versionCounter_;
  resetSearch();
  return id;
}

template<int Dim> int System<Dim>::addPlane(const Vec& point, const Vec& normal, int material) {
  if (!materials_.valid(material))
    throw InputError("wall " + std::to_string(walls_.size()) + ": unknown material id " + std::to_string(material));
  uncheckedGrains_ = true;  // grains must not start inside a new wall either
  return walls_.addPlane(point, normal, material);
}

template<int Dim>
int System<Dim>::addWallMesh(const std::vector<Vec>& vertices, const std::vector<Element>& elements, int material) {
  if (!materials_.valid(material))
    throw InputError("wall " + std::to_string(walls_.size()) + ": unknown material id " + std::to_string(material));
  uncheckedGrains_ = true;
  return walls_.addMesh(vertices, elements, material);
}

template<int Dim> void System<Dim>::setWallVelocity(int wall, const Vec& velocity) {
  walls_.setVelocity(wall, velocity);
}

template<int Dim> void System<Dim>::setPeriodicity(const Periodicity<Dim>& p) {
  for (int d = 0; d < Dim; ++d)
    if (p.periodic[d] && !(p.hi[d] > p.lo[d] && std::isfinite(p.lo[d]) && std::isfinite(p.hi[d])))
      throw InputError("periodicity: axis " + std::to_string(d) + " needs finite lo < hi");
  periodicity_ = p;
  for (auto& x : grains_.position) wrapPeriodic(x);
  resetSearch();
}

template<int Dim> void System<Dim>::setGravity(const Vec& g) {
  if (!g.allFinite()) throw InputError("gravity is not finite");
  gravity_ = g;
}

template<int Dim> void System<Dim>::setExternalForce(int id, const Vec& force, const AngVec& torque) {
  checkId(id, "setExternalForce");
  if (!force.allFinite()) throw InputError(grainName(id) + ": external force is not finite");
  if (!finiteAngular<Dim>(torque)) throw InputError(grainName(id) + ": external torque is not finite");
  const int k = indexOfId_[id];
  if (grains_.externalForce.empty()) {
    grains_.externalForce.assign(grains_.size(), Vec::Zero());
    grains_.externalTorque.assign(grains_.size(), DimTraits<Dim>::zeroAngular());
  }
  grains_.externalForce[k] = force;
  grains_.externalTorque[k] = torque;
}

template<int Dim>
void System<Dim>::setDrag(int id, double beta, const Vec& fluidVelocity, double rotationalBeta,
                          const AngVec& fluidAngularVelocity) {
  checkId(id, "setDrag");
  if (!(beta >= 0.0) || !std::isfinite(beta))
    throw InputError(grainName(id) + ": drag coefficient must be finite and >= 0, got " + std::to_string(beta));
  if (!fluidVelocity.allFinite()) throw InputError(grainName(id) + ": fluid velocity is not finite");
  if (!(rotationalBeta >= 0.0) || !std::isfinite(rotationalBeta))
    throw InputError(grainName(id) + ": rotational drag coefficient must be finite and >= 0, got " +
                     std::to_string(rotationalBeta));
  if (!finiteAngular<Dim>(fluidAngularVelocity))
    throw InputError(grainName(id) + ": fluid angular velocity is not finite");
  const int k = indexOfId_[id];
  if (grains_.dragCoefficient.empty()) {
    grains_.dragCoefficient.assign(grains_.size(), 0.0);
    grains_.fluidVelocity.assign(grains_.size(), Vec::Zero());
    grains_.rotationalDragCoefficient.assign(grains_.size(), 0.0);
    grains_.fluidAngularVelocity.assign(grains_.size(), DimTraits<Dim>::zeroAngular());
  }
  grains_.dragCoefficient[k] = beta;
  grains_.fluidVelocity[k] = fluidVelocity;
  grains_.rotationalDragCoefficient[k] = rotationalBeta;
  grains_.fluidAngularVelocity[k] = fluidAngularVelocity;
}

template<int Dim> void System<Dim>::reorder() {
  const std::vector<int> order = detail::mortonOrder<Dim>(grains_.position.data(), grains_.size());
  bool identity = true;
  for (int k = 0; k < grains_.size() && identity; ++k) identity = order[k] == k;
  if (identity) return;
  grains_.permute(order);
  for (int k = 0; k < grains_.size(); ++k) indexOfId_[grains_.stableId[k]] = k;
  orderVersion_ = ++versionCounter_;
  resetSearch();
}

template<int Dim> StepReport System<Dim>::step(double h) {
  using Contact = typename ContactProblem<Dim>::Contact;
  if (!(h > 0.0) || !std::isfinite(h)) throw InputError("step: time step must be positive and finite");
  const double theta = settings_.theta;
  if (!(theta > 0.0 && theta <= 1.0)) throw InputError("step: theta must lie in (0, 1]");

  StepReport report;
  const int n = grains_.size();
  report.grains = n;

  // ------------------------------------------------------------------ detection
  auto t0 = Clock::now();
  if (settings_.reorderInterval > 0 && stepCount_ % settings_.reorderInterval == 0) reorder();

  double minRadius = std::numeric_limits<double>::infinity(), maxRadius = 0.0;
  for (double r : grains_.radius) {
    minRadius = std::min(minRadius, r);
    maxRadius = std::max(maxRadius, r);
  }
  // The last step's contacts go now, before the neighbour search may build its
  // triangulation: the two never need to coexist (peak memory).
  freeVector(problem_.contacts, settings_.returnFreedMemory);
  freeVector(problemExtra_, settings_.returnFreedMemory);
  std::vector<int>().swap(problemStableIds_);
  // Free velocities (implicit Euler drag) and effective masses, one expression
  // for the alert below and for the problem. The problem's body arrays are filled
  // only after the neighbour search, so that they do not sit beside its
  // triangulation (peak memory): the alert recomputes the free velocities.
  const bool forced = !grains_.externalForce.empty(), dragged = !grains_.dragCoefficient.empty();
  const Vec zero = Vec::Zero();
  auto freeVelocity = [&](int k, double& effectiveMass) -> Vec {
    if (grains_.fixed[k]) {
      effectiveMass = 0.0;  // infinite, marked 0
      return grains_.velocity[k];
    }
    // absent arrays read as zeros, in the same expression (same bits)
    const double m = grains_.mass[k], beta = dragged ? grains_.dragCoefficient[k] : 0.0;
    const Vec& force = forced ? grains_.externalForce[k] : zero;
    const Vec& fluidVelocity = dragged ? grains_.fluidVelocity[k] : zero;
    effectiveMass = m + h * beta;
    return (m * grains_.velocity[k] + h * (force + m * gravity_ + beta * fluidVelocity)) / effectiveMass;
  };
  double maxSpeed = 0.0;
  Vec velocityLo = Vec::Constant(std::numeric_limits<double>::max()), velocityHi = -velocityLo;
  for (int k = 0; k < n; ++k) {
    double effectiveMass;
    const Vec v = freeVelocity(k, effectiveMass);
    maxSpeed = std::max({maxSpeed, v.norm(), grains_.velocity[k].norm()});
    for (const Vec& u : {v, grains_.velocity[k]}) {
      velocityLo = velocityLo.cwiseMin(u);
      velocityHi = velocityHi.cwiseMax(u);
    }
  }
  // Alerts: no pair that can close within the step is missed. Two grains
  // approach at most at 2 max|v - c| for any reference velocity c (here the
  // centre of the velocities' bounding box), so a cloud moving as a whole
  // does not widen the grain-grain alert; a grain approaches a wall at most
  // at |v| + |v_wall|.
  const Vec reference = 0.5 * (velocityLo + velocityHi);
  double spread = 0.0;
  for (int k = 0; k < n; ++k) {
    double effectiveMass;
    const Vec v = freeVelocity(k, effectiveMass);
    spread = std::max({spread, (v - reference).norm(), (grains_.velocity[k] - reference).norm()});
  }
  double wallSpeed = 0.0;
  for (int w = 0; w < walls_.size(); ++w) wallSpeed = std::max(wallSpeed, walls_.velocity(w).norm());
  const double baseAlert = settings_.alertDistance > 0.0 ? settings_.alertDistance : 0.05 * minRadius;
  double alert = std::max(baseAlert, 2.0 * h * spread);
  double wallAlert = std::max(baseAlert, h * (maxSpeed + wallSpeed));
  if (!std::isfinite(alert) || !std::isfinite(wallAlert)) alert = wallAlert = 0.0;  // no grains

  for (int d = 0; d < Dim; ++d)
    if (periodicity_.periodic[d] && n > 0 &&
        periodicity_.hi[d] - periodicity_.lo[d] <= 4.0 * maxRadius + 2.0 * alert)
      throw InputError("periodicity: the period along axis " + std::to_string(d) +
                       " is shorter than twice the interaction range (4 r_max + 2 alert)");

  if (!pairSearch_ && n > 0) {
    searchSkin_ = settings_.skin > 0.0 ? settings_.skin : 0.5 * minRadius;
    pairSearch_ = std::make_unique<detail::PairCandidates<Dim>>(searchSkin_);
    pairSearch_->setPeriodic(periodicity_.periodic, periodicity_.lo, periodicity_.hi);
  }
  if (n > 0) pairSearch_->setReturnFreedMemory(settings_.returnFreedMemory);
  if (n > 0)
    report.neighbourListRebuilt = pairSearch_->update(grains_.position.data(), grains_.radius.data(), n, alert);
  // a rebuild has freed its triangulation and work arrays, ~500 B per grain (3D)
  if (report.neighbourListRebuilt && settings_.returnFreedMemory)
    releaseFreedHeapPages(static_cast<std::size_t>(n) * (Dim == 3 ? 500 : 200));

  // the problem's bodies at their exact size (grains + walls): push_back would double it
  const std::size_t nBodies = static_cast<std::size_t>(n) + walls_.size();
  problem_.velocity.clear();  // a step that threw may have left them filled
  problem_.invMass.clear();
  problem_.invInertia.clear();
  problem_.velocity.reserve(nBodies);
  problem_.invMass.reserve(nBodies);
  problem_.invInertia.reserve(nBodies);
  // The drag torque implicit like the drag: effective inertia I + h betaRot
  auto effectiveInertia = [&](int k) {
    const double betaRot = dragged ? grains_.rotationalDragCoefficient[k] : 0.0;
    return betaRot > 0.0 ? grains_.inertia[k] + h * betaRot : grains_.inertia[k];
  };
  for (int k = 0; k < n; ++k) {
    double effectiveMass;
    problem_.velocity.push_back(freeVelocity(k, effectiveMass));
    const bool fixed = grains_.fixed[k];
    problem_.invMass.push_back(fixed ? 0.0 : 1.0 / effectiveMass);
    problem_.invInertia.push_back(fixed ? 0.0 : 1.0 / effectiveInertia(k));
  }

  const Vec period = periodicity_.hi - periodicity_.lo;
  // Candidates within the alert distance. Grain pairs keep only their indices (12
  // bytes; the gap and normal are recomputed, identically, in the assembly), wall
  // hits keep what the wall query found. Both are sorted by (a, b, element or
  // image) and merged, which is the order of the contacts handed to the solver.
  struct GrainCandidate {
    int a, b;   // storage indices, oriented by stable id (keys survive reordering)
    int image;  // packImage of the shift of b
    bool operator<(const GrainCandidate& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : image < o.image;
    }
  };
  struct WallCandidate {
    int a, b;  // b = n + wall body
    int element;
    double gap;
    Vec normal;
    bool operator<(const WallCandidate& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : element < o.element;
    }
  };
  // gap and unit normal of an oriented grain pair; the one formula for detection and assembly
  auto pairGeometry = [&](int a, int b, const std::array<int, Dim>& image, Vec& normal) {
    Vec xb = grains_.position[b];
    for (int d = 0; d < Dim; ++d) xb[d] += image[d] * period[d];
    const Vec delta = xb - grains_.position[a];
    const double dist = delta.norm();
    normal = dist > 0.0 ? Vec(delta / dist) : Vec(Vec::UnitX());
    return dist - grains_.radius[a] - grains_.radius[b];
  };
  auto orient = [&](const detail::GrainPair<Dim>& pair, int& a, int& b, std::array<int, Dim>& image) {
    a = pair.i;
    b = pair.j;
    image = pair.image;
    if (grains_.stableId[a] > grains_.stableId[b]) {
      std::swap(a, b);
      for (int& sh : image) sh = -sh;
    }
  };
  std::vector<GrainCandidate> grainFound;
  std::vector<WallCandidate> wallFound;
  if (n > 0) {
    std::size_t count = 0;  // exact size first: a few distance tests are cheaper than a doubled buffer
    pairSearch_->forEach([&](const detail::GrainPair<Dim>& pair) {
      int a, b;
      std::array<int, Dim> image;
      orient(pair, a, b, image);
      Vec normal;
      count += pairGeometry(a, b, image, normal) <= alert;
    });
    grainFound.reserve(count);
    pairSearch_->forEach([&](const detail::GrainPair<Dim>& pair) {
      int a, b;
      std::array<int, Dim> image;
      orient(pair, a, b, image);
      Vec normal;
      if (pairGeometry(a, b, image, normal) <= alert) grainFound.push_back(GrainCandidate{a, b, packImage<Dim>(image)});
    });
  }
  if (walls_.size() > 0) {
    std::vector<WallHit<Dim>> hits;
    for (int k = 0; k < n; ++k) {
      hits.clear();
      walls_.query(grains_.position[k], grains_.radius[k], wallAlert, hits);
      // periodic images of the grain for the parts of a mesh across the period
      for (int d = 0; d < Dim; ++d) {
        if (!periodicity_.periodic[d]) continue;
        const double reach = grains_.radius[k] + wallAlert;
        for (int side : {-1, 1}) {
          const double x = grains_.position[k][d];
          const bool near = side > 0 ? x - periodicity_.lo[d] < reach : periodicity_.hi[d] - x < reach;
          if (!near) continue;
          Vec shifted = grains_.position[k];
          shifted[d] += side * period[d];
          std::vector<WallHit<Dim>> imageHits;
          walls_.query(shifted, grains_.radius[k], wallAlert, imageHits);
          for (const auto& hit : imageHits) {
            bool duplicate = false;  // planes parallel to the axis give the same hit again
            for (const auto& other : hits)
              duplicate = duplicate || (other.body == hit.body && other.element == hit.element);
            if (!duplicate) hits.push_back(hit);
          }
        }
      }
      for (const auto& hit : hits) wallFound.push_back(WallCandidate{k, n + hit.body, hit.element, hit.gap, hit.normal});
    }
  }
  std::sort(grainFound.begin(), grainFound.end());
  std::sort(wallFound.begin(), wallFound.end());
  report.timeDetection = secondsSince(t0);

  // ------------------------------------------------------------------ assembly
  t0 = Clock::now();
  const int nWalls = walls_.size();
  for (int w = 0; w < nWalls; ++w) {
    problem_.velocity.push_back(walls_.velocity(w));
    problem_.invMass.push_back(0.0);
    problem_.invInertia.push_back(0.0);
  }
  problem_.hTheta = h * theta;
  const std::size_t nFound = grainFound.size() + wallFound.size();
  problem_.contacts.reserve(nFound);
  problemExtra_.reserve(nFound);
  auto add = [&](int a, int b, int extra, double gap, const Vec& normal) {
    const bool wall = b >= n;
    if (uncheckedGrains_) {
      const double rb = wall ? grains_.radius[a] : grains_.radius[b];
      const double allowed = settings_.overlapTolerance * std::min(grains_.radius[a], rb);
      if (gap < -allowed) {
        const std::string other = wall ? "wall " + std::to_string(b - n) : grainName(grains_.stableId[b]);
        throw InputError(grainName(grains_.stableId[a]) + " overlaps " + other + " by " + formatNumber(-gap) +
                         " m at start (tolerance " + formatNumber(allowed) + " m)");
      }
    }
    const int materialB = wall ? walls_.material(b - n) : grains_.material[b];
    const ContactLaw& law = materials_.contactLaw(grains_.material[a], materialB);
    Contact c;
    c.a = a;
    c.b = b;
    c.normal = normal;
    const std::array<Vec, Dim - 1> tangent = c.tangents();
    c.leverA = grains_.radius[a];
    c.leverB = wall ? 0.0 : grains_.radius[b];
    c.wn = problem_.invMass[a] + problem_.invMass[b];
    if (!(c.wn > 0.0)) return;  // two immovable bodies
    c.wt = c.wn + c.leverA * c.leverA * problem_.invInertia[a] + c.leverB * c.leverB * problem_.invInertia[b];
    c.friction = law.friction;
    const Vec velocityB = wall ? walls_.velocity(b - n) : grains_.velocity[b];
    const double normalVelocityBefore = (velocityB - grains_.velocity[a]).dot(normal);
    c.targetNormalVelocity = -law.restitution * normalVelocityBefore;
    c.gapAtTheta = gap + h * (1.0 - theta) * normalVelocityBefore;
    const Key key{grains_.stableId[a], wall ? -1 - (b - n) : grains_.stableId[b], extra};
    const auto it = std::lower_bound(memory_.begin(), memory_.end(), key,
                                     [](const typename State::Remembered& r, const Key& k) { return r.key < k; });
    if (it != memory_.end() && it->key == key) {
      c.impulse[0] = std::max(0.0, it->impulse.dot(c.normal));
      for (int d = 1; d < Dim; ++d) c.impulse[d] = c.friction > 0.0 ? it->impulse.dot(tangent[d - 1]) : 0.0;
      // a rotated frame may leave the remembered impulse outside the cone
      double tangent2 = 0.0;
      for (int d = 1; d < Dim; ++d) tangent2 += c.impulse[d] * c.impulse[d];
      const double limit = c.friction * c.impulse[0];
      if (tangent2 > limit * limit)
        for (int d = 1; d < Dim; ++d) c.impulse[d] *= limit / std::sqrt(tangent2);
    }
    problem_.contacts.push_back(c);
    problemExtra_.push_back(extra);
  };
  // merge of the two sorted lists; for one grain a, grain partners (b < n) come first
  std::size_t ig = 0, iw = 0;
  while (ig < grainFound.size() || iw < wallFound.size()) {
    const bool takeGrain =
        iw == wallFound.size() || (ig < grainFound.size() && grainFound[ig].a <= wallFound[iw].a);
    if (takeGrain) {
      const GrainCandidate& f = grainFound[ig++];
      const std::array<int, Dim> image = unpackImage<Dim>(f.image);
      Vec normal;
      const double gap = pairGeometry(f.a, f.b, image, normal);
      add(f.a, f.b, f.image, gap, normal);
    } else {
      const WallCandidate& f = wallFound[iw++];
      add(f.a, f.b, f.element, f.gap, f.normal);
    }
  }
  freeVector(grainFound, settings_.returnFreedMemory);
  freeVector(wallFound, settings_.returnFreedMemory);
  // The warm-start memory has been read; it is rebuilt from the solution at the
  // end of the step, so it need not sit beside the solver's arrays (peak memory).
  freeVector(memory_, settings_.returnFreedMemory);
  // Free angular velocities, in the grains' own array: it goes to the solver and
  // comes back with the end-of-step values, so no copy of it sits beside the
  // solver's bodies (24 B per grain in 3D). Nothing from here to the update throws
  // an InputError, which would leave the grains without it.
  problem_.angularVelocity = std::move(grains_.angularVelocity);
  grains_.angularVelocity = std::vector<AngVec>();
  problem_.angularVelocity.reserve(nBodies);
  for (int k = 0; k < n; ++k)
    if (!grains_.fixed[k]) {
      const AngVec& torque = forced ? grains_.externalTorque[k] : DimTraits<Dim>::zeroAngular();
      const double betaRot = dragged ? grains_.rotationalDragCoefficient[k] : 0.0;
      if (betaRot > 0.0) {
        const AngVec& fluidSpin = grains_.fluidAngularVelocity[k];
        problem_.angularVelocity[k] =
            (grains_.inertia[k] * problem_.angularVelocity[k] + h * (torque + betaRot * fluidSpin)) /
            effectiveInertia(k);
      } else {
        // the same bits as without a drag torque at all
        problem_.angularVelocity[k] = problem_.angularVelocity[k] + (h / grains_.inertia[k]) * torque;
      }
    }
  for (int w = 0; w < nWalls; ++w) problem_.angularVelocity.push_back(DimTraits<Dim>::zeroAngular());
  if (settings_.recordContactProblem) {
    recordedProblem_ = problem_;
    haveRecordedProblem_ = true;
  }
  report.contacts = static_cast<int>(problem_.contacts.size());
  report.timeAssembly = secondsSince(t0);

  // ------------------------------------------------------------------ solve
  t0 = Clock::now();
  const SolveReport solve = detail::solveNlgsReleasingInputs(problem_, settings_.solver);
  report.iterations = solve.iterations;
  report.contactUpdates = solve.contactUpdates;
  report.dormantJoined = solve.dormantJoined;
  report.residual = solve.residual;
  report.converged = solve.converged;
  report.activeContacts = solve.activeContacts;
  report.timeSolve = secondsSince(t0);

  // ------------------------------------------------------------------ update
  t0 = Clock::now();
  // predicted end-of-step gaps, then the frictionless position projection
  const int nContacts = report.contacts;
  std::vector<double> gapEnd(nContacts);
  bool needsProjection = false;
  for (int ic = 0; ic < nContacts; ++ic) {
    const Contact& c = problem_.contacts[ic];
    gapEnd[ic] = c.gapAtTheta + problem_.hTheta * (problem_.velocity[c.b] - problem_.velocity[c.a]).dot(c.normal);
    const double rb = c.b < n ? grains_.radius[c.b] : grains_.radius[c.a];
    if (gapEnd[ic] < -settings_.penetrationTolerance * std::min(grains_.radius[c.a], rb)) needsProjection = true;
  }
  std::vector<Vec> correction;
  if (needsProjection) {
    correction.assign(n + nWalls, Vec::Zero());
    report.projectionIterations = projectPositions<Dim>(problem_.contacts, gapEnd, grains_,
                                                        0.1 * settings_.penetrationTolerance,
                                                        settings_.maxProjectionIterations, correction,
                                                        report.projectionVisits);
  }
  for (int ic = 0; ic < nContacts; ++ic) {
    const Contact& c = problem_.contacts[ic];
    double g = gapEnd[ic];
    if (needsProjection) g += (correction[c.b] - correction[c.a]).dot(c.normal);
    report.maxInterpenetration = std::max(report.maxInterpenetration, -g);
  }

  for (int k = 0; k < n; ++k) {
    const Vec newVelocity = problem_.velocity[k];
    grains_.position[k] += h * (theta * newVelocity + (1.0 - theta) * grains_.velocity[k]);
    if (needsProjection) grains_.position[k] += correction[k];
    wrapPeriodic(grains_.position[k]);
    grains_.velocity[k] = newVelocity;
  }
  grains_.angularVelocity = std::move(problem_.angularVelocity);
  problem_.angularVelocity = std::vector<AngVec>();
  grains_.angularVelocity.resize(n);  // drops the walls' entries, keeps the capacity for the next step
  walls_.advance(h);
  freeVector(gapEnd, settings_.returnFreedMemory);
  freeVector(correction, settings_.returnFreedMemory);
  freeVector(problem_.velocity, settings_.returnFreedMemory);  // read back; re-made at the next step

  // warm-start memory for the next step, at its exact size
  std::size_t nActive = 0;
  for (const Contact& c : problem_.contacts) nActive += c.impulse[0] > 0.0;
  memory_.reserve(nActive);
  for (int ic = 0; ic < nContacts; ++ic) {
    const Contact& c = problem_.contacts[ic];
    if (!(c.impulse[0] > 0.0)) continue;
    Vec global = c.impulse[0] * c.normal;
    const std::array<Vec, Dim - 1> tangent = c.tangents();
    for (int d = 1; d < Dim; ++d) global += c.impulse[d] * tangent[d - 1];
    const bool wall = c.b >= n;
    const Key key{grains_.stableId[c.a], wall ? -1 - (c.b - n) : grains_.stableId[c.b], problemExtra_[ic]};
    memory_.push_back(typename State::Remembered{key, global});
  }
  std::sort(memory_.begin(), memory_.end(),
            [](const typename State::Remembered& x, const typename State::Remembered& y) { return x.key < y.key; });
  uncheckedGrains_ = false;
  time_ += h;
  ++stepCount_;
  report.timeUpdate = secondsSince(t0);
  return report;
}

template<int Dim> std::vector<char> System<Dim>::heldGrains() const {
  const int n = grains_.size();
  const std::vector<int>& ids = problemStableIds_.empty() ? grains_.stableId : problemStableIds_;
  // union-find over the grains plus one node (n) for all walls and fixed grains
  std::vector<int> parent(n + 1);
  for (int k = 0; k <= n; ++k) parent[k] = k < n && grains_.fixed[k] ? n : k;
  auto root = [&](int k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  // pressed: a normal impulse above the solver's precision (tolerance x the largest
  // one); a bed lifted as a block along frictional side walls keeps round-off
  // impulses there, 1e-11 of the largest, that must not make it held
  double largest = 0.0;
  for (const auto& c : problem_.contacts) largest = std::max(largest, c.impulse[0]);
  const double pressed = settings_.solver.tolerance * largest;
  for (const auto& c : problem_.contacts) {
    if (!(c.impulse[0] > pressed)) continue;
    const int ra = root(c.a), rb = root(c.b >= n ? n : c.b);
    if (ra == rb) continue;
    // the ground stays the root of its cluster
    if (ra == n) parent[rb] = n;
    else parent[ra] = rb;
  }
  std::vector<char> supported(n, 0);
  for (int k = 0; k < n; ++k) supported[ids[k]] = root(k) == n;
  return supported;
}

template<int Dim> std::vector<ContactInfo<Dim>> System<Dim>::contacts() const {
  std::vector<ContactInfo<Dim>> out;
  const int n = grains_.size();
  // storage index -> stable id as it was at the step (restoreState may have reordered since)
  const std::vector<int>& ids = problemStableIds_.empty() ? grains_.stableId : problemStableIds_;
  for (std::size_t ic = 0; ic < problem_.contacts.size(); ++ic) {
    const auto& c = problem_.contacts[ic];
    ContactInfo<Dim> info;
    info.grain = ids[c.a];
    if (c.b >= n) {
      info.wall = c.b - n;
      info.wallElement = problemExtra_[ic];
    } else {
      info.otherGrain = ids[c.b];
      info.image = unpackImage<Dim>(problemExtra_[ic]);
    }
    info.normal = c.normal;
    info.impulse = c.impulse;
    info.globalImpulse = c.impulse[0] * c.normal;
    const std::array<Vec, Dim - 1> tangent = c.tangents();
    for (int d = 1; d < Dim; ++d) info.globalImpulse += c.impulse[d] * tangent[d - 1];
    out.push_back(info);
  }
  return out;
}

template<int Dim> typename System<Dim>::State System<Dim>::saveState() const {
  State s;
  s.grains = grains_;
  // forces and drag are not part of the state (restoreState keeps the current ones)
  std::vector<Vec>().swap(s.grains.externalForce);
  std::vector<AngVec>().swap(s.grains.externalTorque);
  std::vector<double>().swap(s.grains.dragCoefficient);
  std::vector<Vec>().swap(s.grains.fluidVelocity);
  std::vector<double>().swap(s.grains.rotationalDragCoefficient);
  std::vector<AngVec>().swap(s.grains.fluidAngularVelocity);
  s.wallOffsets = walls_.offsets();
  s.impulses = memory_;
  s.time = time_;
  s.stepCount = stepCount_;
  s.orderVersion = orderVersion_;
  return s;
}

template<int Dim> void System<Dim>::restoreState(const State& s) {
  if (s.grains.size() != grains_.size())
    throw InputError("restoreState: the state has " + std::to_string(s.grains.size()) + " grains, the system " +
                     std::to_string(grains_.size()));
  // restore keeps the caller's current forces and drag, which the coupled loop sets anew
  const bool forced = !grains_.externalForce.empty(), dragged = !grains_.dragCoefficient.empty();
  std::vector<Vec> force(forced ? grains_.size() : 0), fluidVelocity(dragged ? grains_.size() : 0);
  std::vector<AngVec> torque(forced ? grains_.size() : 0);
  std::vector<double> beta(dragged ? grains_.size() : 0), betaRot(beta.size());
  std::vector<AngVec> fluidSpin(beta.size());
  for (int k = 0; k < grains_.size(); ++k) {
    const int id = grains_.stableId[k];
    if (forced) {
      force[id] = grains_.externalForce[k];
      torque[id] = grains_.externalTorque[k];
    }
    if (dragged) {
      beta[id] = grains_.dragCoefficient[k];
      fluidVelocity[id] = grains_.fluidVelocity[k];
      betaRot[id] = grains_.rotationalDragCoefficient[k];
      fluidSpin[id] = grains_.fluidAngularVelocity[k];
    }
  }
  if (s.orderVersion != orderVersion_ && !problem_.contacts.empty() && problemStableIds_.empty())
    problemStableIds_ = grains_.stableId;  // contacts() of the last step stays valid
  grains_ = s.grains;
  grains_.externalForce.resize(force.size());
  grains_.externalTorque.resize(torque.size());
  grains_.dragCoefficient.resize(beta.size());
  grains_.fluidVelocity.resize(fluidVelocity.size());
  grains_.rotationalDragCoefficient.resize(betaRot.size());
  grains_.fluidAngularVelocity.resize(fluidSpin.size());
  for (int k = 0; k < grains_.size(); ++k) {
    const int id = grains_.stableId[k];
    indexOfId_[id] = k;
    if (forced) {
      grains_.externalForce[k] = force[id];
      grains_.externalTorque[k] = torque[id];
    }
    if (dragged) {
      grains_.dragCoefficient[k] = beta[id];
      grains_.fluidVelocity[k] = fluidVelocity[id];
      grains_.rotationalDragCoefficient[k] = betaRot[id];
      grains_.fluidAngularVelocity[k] = fluidSpin[id];
    }
  }
  walls_.setOffsets(s.wallOffsets);
  memory_ = s.impulses;
  time_ = s.time;
  stepCount_ = s.stepCount;
  if (s.orderVersion != orderVersion_) {
    orderVersion_ = s.orderVersion;
    resetSearch();
  }
}

template<int Dim> const ContactProblem<Dim>& System<Dim>::lastContactProblem() const {
  if (!haveRecordedProblem_)
    throw InputError("no contact problem recorded: set settings().recordContactProblem before step()");
  return recordedProblem_;
}

template<int Dim> void System<Dim>::writeLastContactProblem(const std::string& path) const {
  writeContactProblem(lastContactProblem(), path);
}

template class System<2>;
template class System<3>;

}  // namespace nscd
