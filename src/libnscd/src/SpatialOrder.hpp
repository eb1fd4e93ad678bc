// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: Morton (Z-order) permutation of points, for memory locality.
#pragma once

#include "nscd/Core.hpp"

#include <vector>

namespace nscd::detail {

// order[k] = index of the point that goes to position k. Ties keep input order.
template<int Dim> std::vector<int> mortonOrder(const VecT<Dim>* points, int n);

}  // namespace nscd::detail
