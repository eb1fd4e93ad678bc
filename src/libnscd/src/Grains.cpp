// SPDX-License-Identifier: GPL-3.0-or-later
#include "nscd/Grains.hpp"

#include <cmath>

namespace nscd {

template<> double grainVolume<2>(double r) { return M_PI * r * r; }
template<> double grainVolume<3>(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
template<> double grainInertia<2>(double m, double r) { return 0.5 * m * r * r; }
template<> double grainInertia<3>(double m, double r) { return 0.4 * m * r * r; }

namespace {
template<class T> void permuteArray(std::vector<T>& a, const std::vector<int>& order) {
  if (a.empty()) return;  // an optional array not in use
  std::vector<T> out;
  out.reserve(a.size());
  for (int k : order) out.push_back(a[k]);
  a.swap(out);
}
}  // namespace

template<int Dim> void Grains<Dim>::permute(const std::vector<int>& order) {
  permuteArray(position, order);
  permuteArray(velocity, order);
  permuteArray(angularVelocity, order);
  permuteArray(radius, order);
  permuteArray(mass, order);
  permuteArray(inertia, order);
  permuteArray(material, order);
  permuteArray(fixed, order);
  permuteArray(stableId, order);
  permuteArray(externalForce, order);
  permuteArray(externalTorque, order);
  permuteArray(dragCoefficient, order);
  permuteArray(fluidVelocity, order);
  permuteArray(rotationalDragCoefficient, order);
  permuteArray(fluidAngularVelocity, order);
}

template struct Grains<2>;
template struct Grains<3>;

}  // namespace nscd
