// SPDX-License-Identifier: GPL-3.0-or-later
// Grains stored as a structure of arrays, in spatial (Morton) order.
#pragma once

#include "nscd/Core.hpp"

#include <vector>

namespace nscd {

// Mass convention.
//  - Dim = 3, spheres: volume 4/3 pi r^3, mass rho V, inertia 2/5 m r^2.
//  - Dim = 2, disks in the x-y plane, per unit depth: "volume" pi r^2 (an area
//    times 1 m), mass rho pi r^2, inertia m r^2 / 2 about z. Forces passed to a 2D
//    system are therefore per unit depth too (N/m), like the paper's own code.
template<int Dim> double grainVolume(double radius);
template<int Dim> double grainInertia(double mass, double radius);

// Storage index k runs over the current (spatial) order; stableId[k] is the id
// returned by System::addGrain and never changes. All arrays have the same size.
template<int Dim> struct Grains {
  using Vec = VecT<Dim>;
  using AngVec = AngVecT<Dim>;

  std::vector<Vec> position;
  std::vector<Vec> velocity;
  std::vector<AngVec> angularVelocity;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<int> material;
  std::vector<char> fixed;  // 1: infinite mass, moves with its own velocity
  std::vector<int> stableId;

  // Set by the caller every coupled step (they persist until changed). Allocated
  // by the first setExternalForce / setDrag: empty means zero for every grain
  // (a dry scene does not pay 112 B per grain in 3D for them).
  std::vector<Vec> externalForce;       // with externalTorque: both empty or both of size()
  std::vector<AngVec> externalTorque;
  std::vector<double> dragCoefficient;  // beta_i in N s/m (2D: per unit depth); with fluidVelocity
  std::vector<Vec> fluidVelocity;       // u_f,i
  // The drag torque's coefficient and the fluid's angular velocity (half its vorticity) at the
  // grain: torque betaRot_i (Omega_f,i - omega_i), in N m s (2D: per unit depth); allocated with
  // dragCoefficient
  std::vector<double> rotationalDragCoefficient;
  std::vector<AngVec> fluidAngularVelocity;

  int size() const { return static_cast<int>(position.size()); }
  // Reorders every array: new index k holds the grain that was at order[k].
  void permute(const std::vector<int>& order);
};

}  // namespace nscd
