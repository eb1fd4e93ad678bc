// SPDX-License-Identifier: GPL-3.0-or-later
// Small helpers shared by the libnscd unit tests.
#pragma once

#include "nscd/nscd.hpp"

#include <cmath>

namespace nscdtest {

constexpr double g = 9.81;

template<int Dim> nscd::VecT<Dim> up() {
  nscd::VecT<Dim> v = nscd::VecT<Dim>::Zero();
  v[Dim - 1] = 1.0;
  return v;
}

template<int Dim> double kineticEnergy(const nscd::System<Dim>& sys) {
  const auto& gr = sys.grains();
  double e = 0.0;
  for (int k = 0; k < gr.size(); ++k) {
    e += 0.5 * gr.mass[k] * gr.velocity[k].squaredNorm();
    if constexpr (Dim == 2) e += 0.5 * gr.inertia[k] * gr.angularVelocity[k] * gr.angularVelocity[k];
    else e += 0.5 * gr.inertia[k] * gr.angularVelocity[k].squaredNorm();
  }
  return e;
}

inline double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

}  // namespace nscdtest
