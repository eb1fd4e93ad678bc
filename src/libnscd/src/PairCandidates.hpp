// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: grain-grain candidate pairs behind one interface. When the CGAL
// neighbour search (nscd/NeighbourSearch.hpp) is part of the build it is used;
// otherwise a brute-force Verlet list with the same contract stands in.
#pragma once

#include "nscd/Core.hpp"

#include <array>
#include <memory>
#include <vector>

namespace nscd::detail {

template<int Dim> struct GrainPair {
  int i, j;                  // storage indices, i < j
  std::array<int, Dim> image;  // j is taken at x_j + image * period
};

template<int Dim> class PairCandidates {
 public:
  using Vec = VecT<Dim>;
  explicit PairCandidates(double skin);
  ~PairCandidates();
  void setPeriodic(const std::array<bool, Dim>& periodic, const Vec& lo, const Vec& hi);
  // Superset of all pairs with gap <= alert. Returns true if the list was rebuilt.
  bool update(const Vec* positions, const double* radii, int n, double alert);
  const std::vector<GrainPair<Dim>>& candidates() const { return pairs_; }
  int nRebuilds() const { return rebuilds_; }
  static const char* backend();  // "CGAL NeighbourSearch" or "brute force"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<GrainPair<Dim>> pairs_;
  int rebuilds_ = 0;
};

}  // namespace nscd::detail
