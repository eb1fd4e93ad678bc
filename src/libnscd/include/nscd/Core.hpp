// SPDX-License-Identifier: GPL-3.0-or-later
// Basic types shared by every part of libnscd.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace nscd {

// Angular quantities: a scalar about z for disks in the x-y plane (Dim = 2),
// a vector for spheres (Dim = 3).
template<int Dim> struct DimTraits;

template<> struct DimTraits<2> {
  using Vec = Eigen::Vector2d;
  using AngVec = double;
  static AngVec zeroAngular() { return 0.0; }
};

template<> struct DimTraits<3> {
  using Vec = Eigen::Vector3d;
  using AngVec = Eigen::Vector3d;
  static AngVec zeroAngular() { return Eigen::Vector3d::Zero(); }
};

template<int Dim> using VecT = typename DimTraits<Dim>::Vec;
template<int Dim> using AngVecT = typename DimTraits<Dim>::AngVec;

// Raised for every piece of bad input (non-positive radius or density, NaN,
// unknown material or id, initial overlaps, ...). The message names the grain
// (by stable id) or wall and the offending quantity.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace nscd
