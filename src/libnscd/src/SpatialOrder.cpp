// SPDX-License-Identifier: GPL-3.0-or-later
#include "SpatialOrder.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace nscd::detail {

namespace {

// Spreads the low bits of x so that Dim-1 zero bits separate consecutive bits.
std::uint64_t spreadBits(std::uint64_t x, int dim) {
  std::uint64_t out = 0;
  const int bits = dim == 2 ? 32 : 21;
  for (int b = 0; b < bits; ++b) out |= ((x >> b) & 1u) << (dim * b);
  return out;
}

}  // namespace

template<int Dim> std::vector<int> mortonOrder(const VecT<Dim>* points, int n) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n < 2) return order;
  VecT<Dim> lo = points[0], hi = points[0];
  for (int k = 1; k < n; ++k) {
    lo = lo.cwiseMin(points[k]);
    hi = hi.cwiseMax(points[k]);
  }
  const double levels = Dim == 2 ? 4294967295.0 : 2097151.0;
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::uint64_t> code(n);
  for (int k = 0; k < n; ++k) {
    std::uint64_t c = 0;
    for (int d = 0; d < Dim; ++d) {
      const auto q = static_cast<std::uint64_t>((points[k][d] - lo[d]) / extent * levels);
      c |= spreadBits(q, Dim) << d;
    }
    code[k] = c;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

template std::vector<int> mortonOrder<2>(const VecT<2>*, int);
template std::vector<int> mortonOrder<3>(const VecT<3>*, int);

}  // namespace nscd::detail
