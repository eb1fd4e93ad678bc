// SPDX-License-Identifier: GPL-3.0-or-later
// Rigid walls: infinite planes, segment chains (2D) and triangle meshes (3D).
#pragma once

#include "nscd/Core.hpp"

#include <array>
#include <memory>
#include <vector>

namespace nscd {

// One grain-wall proximity found by Walls::query.
template<int Dim> struct WallHit {
  int body = -1;      // wall body id
  int element = 0;    // plane: 0; mesh: segment/triangle index (key for warm start)
  double gap = 0.0;   // distance from the grain surface to the wall (negative: overlap)
  VecT<Dim> normal;   // unit vector from the grain centre towards the wall
};

// A wall body is one plane or one mesh with a material and a prescribed
// translational velocity; it moves rigidly with that velocity every step.
// Planes are one-sided: grains live on the side the normal points to.
// Mesh elements are two-sided (thin walls, OpenFOAM patches) and must not be degenerate.
template<int Dim> class Walls {
 public:
  using Vec = VecT<Dim>;
  using Element = std::array<int, Dim>;  // 2 vertex ids (segment) or 3 (triangle)

  Walls();
  ~Walls();
  Walls(const Walls&);
  Walls& operator=(const Walls&);

  int addPlane(const Vec& point, const Vec& normal, int material);
  // Dim = 2: elements are segments; Dim = 3: triangles. Throws InputError on
  // out-of-range vertex ids, NaN coordinates or degenerate elements.
  int addMesh(const std::vector<Vec>& vertices, const std::vector<Element>& elements, int material);

  void setVelocity(int body, const Vec& velocity);
  const Vec& velocity(int body) const;
  int material(int body) const;
  int size() const;
  // Rigid translation of every wall by its velocity times h.
  void advance(double h);
  // Accumulated translation of each body (part of the saved state).
  std::vector<Vec> offsets() const;
  void setOffsets(const std::vector<Vec>& offsets);

  // Appends every wall element whose gap to the sphere (centre, radius) is <= alert.
  // On a mesh, an edge or vertex contact is kept only if its normal lies in the
  // feature's normal cone (spanned by the elements around it) and no kept face or
  // edge contact contains the feature, so a grain rolling over a flat mesh sees
  // one contact, exactly like a plane, while convex edges and mesh borders act.
  void query(const Vec& centre, double radius, double alert, std::vector<WallHit<Dim>>& out) const;

 private:
  struct Body;
  std::vector<std::unique_ptr<Body>> bodies_;
  void checkBody(int body) const;
};

}  // namespace nscd
