// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: grain-grain candidate pairs behind one interface. When the CGAL
// neighbour search (nscd/NeighbourSearch.hpp) is part of the build it is used;
// otherwise a brute-force Verlet list with the same contract stands in.
#pragma once

#include "PackedPairs.hpp"
#include "nscd/Core.hpp"

#include <array>
#include <memory>
#include <vector>

// Define NSCD_BRUTE_FORCE_SEARCH to force the stand-in (e.g. to test it).
#if __has_include("nscd/NeighbourSearch.hpp") && !defined(NSCD_BRUTE_FORCE_SEARCH)
#include "nscd/NeighbourSearch.hpp"
#define NSCD_HAVE_NEIGHBOUR_SEARCH 1
#else
#define NSCD_HAVE_NEIGHBOUR_SEARCH 0
#endif

namespace nscd::detail {

#if NSCD_HAVE_NEIGHBOUR_SEARCH
template<int Dim> using GrainPair = CandidatePair<Dim>;
#else
template<int Dim> struct GrainPair {
  int i, j;                  // storage indices, i < j
  std::array<int, Dim> image;  // j is taken at x_j + image * period
};
#endif

template<int Dim> class PairCandidates {
 public:
  using Vec = VecT<Dim>;
  explicit PairCandidates(double skin);
  ~PairCandidates();
  void setPeriodic(const std::array<bool, Dim>& periodic, const Vec& lo, const Vec& hi);
  // Whether a rebuild hands the pages of its freed list back to the OS
  // (StepSettings::returnFreedMemory)
  void setReturnFreedMemory(bool returnFreedMemory) { returnFreedMemory_ = returnFreedMemory; }
  // Superset of all pairs with gap <= alert. Returns true if the list was rebuilt.
  bool update(const Vec* positions, const double* radii, int n, double alert);
  // f(const GrainPair<Dim>&) for every candidate, in the order the search built them.
  // The list is cached between rebuilds as PackedPairs (~4 instead of 20 B per pair
  // in 3D, for the whole step), not as the search's own vector.
  template<class F> void forEach(F&& f) const { packed_.template forEach<GrainPair<Dim>>(f); }
  std::size_t size() const { return packed_.size(); }
  int nRebuilds() const { return rebuilds_; }
  static const char* backend();  // "CGAL NeighbourSearch" or "brute force"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PackedPairs<Dim> packed_;
  int rebuilds_ = 0;
  bool returnFreedMemory_ = false;
};

}  // namespace nscd::detail
