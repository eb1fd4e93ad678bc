// SPDX-License-Identifier: GPL-3.0-or-later
#include "PairCandidates.hpp"

#include "Memory.hpp"
#include "VerletCriterion.hpp"

#include <algorithm>
#include <cmath>

namespace nscd::detail {

namespace {

// Alert distance the candidate list is built for, given the one requested by
// this step and the one in use (negative: none yet). A change means a rebuild, so
// there is hysteresis both ways: growth takes 50 % headroom (an accelerating fall
// would otherwise rebuild every step), and the alert shrinks back only once the
// request has dropped below a quarter of the alert in use. Why shrink at all: the
// request is 2 h v_max, set by the fastest grain of an impact, and a list kept at
// that width after the grains have come to rest holds several times the pairs
// that can touch, all of them traversed at every step.
double alertToUse(double requested, double inUse) {
  if (inUse < 0.0 || requested > inUse) return std::max(requested, 1.5 * inUse);
  if (requested < 0.25 * inUse) return 1.5 * requested;
  return inUse;
}

}  // namespace

#if NSCD_HAVE_NEIGHBOUR_SEARCH

// Adapter over the CGAL search. It is recreated whenever the alert distance in
// use changes (alertToUse), so the superset guarantee never depends on how the
// search treats a changed alert between rebuilds.
template<int Dim> struct PairCandidates<Dim>::Impl {
  double skin;
  PeriodicBox<Dim> box;
  double alertInUse = -1.0;
  std::unique_ptr<NeighbourSearch<Dim>> search;
};

template<int Dim> const char* PairCandidates<Dim>::backend() { return "CGAL NeighbourSearch"; }

template<int Dim> PairCandidates<Dim>::PairCandidates(double skin) : impl_(std::make_unique<Impl>()) {
  impl_->skin = skin;
}

template<int Dim>
void PairCandidates<Dim>::setPeriodic(const std::array<bool, Dim>& periodic, const Vec& lo, const Vec& hi) {
  impl_->box.periodic = periodic;
  for (int d = 0; d < Dim; ++d) {
    impl_->box.lo[d] = lo[d];
    impl_->box.hi[d] = hi[d];
  }
  impl_->search.reset();
}

template<int Dim> bool PairCandidates<Dim>::update(const Vec* x, const double* r, int n, double alert) {
  const double wanted = alertToUse(alert, impl_->alertInUse);
  if (!impl_->search || wanted != impl_->alertInUse) {
    impl_->alertInUse = wanted;
    impl_->search = std::make_unique<NeighbourSearch<Dim>>(impl_->skin);
    impl_->search->setPeriodicBox(impl_->box);
  }
  bool rebuilt;
  try {
    rebuilt = impl_->search->update(x, r, n, impl_->alertInUse);
  } catch (...) {
    packed_.clear();  // never serve a stale list
    throw;
  }
  if (rebuilt) {
    std::vector<GrainPair<Dim>> pairs = impl_->search->takeCandidates();
    packed_.assign(pairs);
    freeVector(pairs, returnFreedMemory_);
    ++rebuilds_;
  }
  return rebuilt;
}

#else

// Brute-force Verlet list: all pairs within alert + skin (nearest periodic
// image), rebuilt when movedBeyondHalfSkin or the alert in use changes (alertToUse).
// O(n^2) per rebuild: a stand-in until the CGAL search is in the build.
template<int Dim> struct PairCandidates<Dim>::Impl {
  double skin;
  std::array<bool, Dim> periodic{};
  VecT<Dim> lo = VecT<Dim>::Zero(), hi = VecT<Dim>::Zero();
  std::vector<VecT<Dim>> reference;
  double alertInUse = -1.0;
};

template<int Dim> const char* PairCandidates<Dim>::backend() { return "brute force"; }

template<int Dim> PairCandidates<Dim>::PairCandidates(double skin) : impl_(std::make_unique<Impl>()) {
  impl_->skin = skin;
}

template<int Dim>
void PairCandidates<Dim>::setPeriodic(const std::array<bool, Dim>& periodic, const Vec& lo, const Vec& hi) {
  impl_->periodic = periodic;
  impl_->lo = lo;
  impl_->hi = hi;
  impl_->reference.clear();
}

template<int Dim> bool PairCandidates<Dim>::update(const Vec* x, const double* r, int n, double alert) {
  Impl& m = *impl_;
  const double wanted = alertToUse(alert, m.alertInUse);
  bool rebuild = static_cast<int>(m.reference.size()) != n || wanted != m.alertInUse;
  if (!rebuild) rebuild = movedBeyondHalfSkin(x, m.reference.data(), n, m.skin);
  if (!rebuild) return false;

  m.alertInUse = wanted;
  m.reference.assign(x, x + n);
  std::vector<GrainPair<Dim>> pairs;
  const Vec period = m.hi - m.lo;
  const double reach = m.alertInUse + m.skin;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      Vec d = x[j] - x[i];
      std::array<int, Dim> image{};
      for (int a = 0; a < Dim; ++a)
        if (m.periodic[a]) {
          image[a] = -static_cast<int>(std::lround(d[a] / period[a]));
          d[a] += image[a] * period[a];
        }
      const double reachIJ = r[i] + r[j] + reach;
      if (d.squaredNorm() <= reachIJ * reachIJ) pairs.push_back(GrainPair<Dim>{i, j, image});
    }
  packed_.assign(pairs);
  ++rebuilds_;
  return true;
}

#endif

template<int Dim> PairCandidates<Dim>::~PairCandidates() = default;

template class PairCandidates<2>;
template class PairCandidates<3>;

}  // namespace nscd::detail
