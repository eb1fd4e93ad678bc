// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: when a cached candidate list (built with threshold alert + skin) must
// be rebuilt. One rule for the CGAL search and the brute-force stand-in.
#pragma once

namespace nscd::detail {

// True unless every grain's displacement since the build, d_k = x_k - x0_k, lies
// within skin / 2 of a common reference c, tried as c = 0 (the plain Verlet test)
// and as the centre of the displacements' bounding box. Why that suffices: a
// pair's gap changes by at most |d_i - d_j| <= |d_i - c| + |d_j - c| <= skin, so
// every pair now within the alert distance was within alert + skin at the build.
// Why the second reference: a cloud moving as a whole (free fall, a settling
// swarm) keeps its list, where the plain test rebuilt it every few steps. Why the
// first as well: the box centre does not minimise the largest Euclidean distance,
// so for grains jiggling about their build positions it can be the worse one.
// Positions wrapped across a periodic face jump by a period, far beyond skin / 2,
// so a wrap always rebuilds (the cached images refer to the positions at the build).
template<class Vec> bool movedBeyondHalfSkin(const Vec* x, const Vec* x0, int n, double skin) {
  const double limit2 = 0.25 * skin * skin;
  bool withinOfZero = true;
  for (int k = 0; k < n && withinOfZero; ++k) withinOfZero = (x[k] - x0[k]).squaredNorm() <= limit2;
  if (withinOfZero) return false;
  Vec lo = x[0] - x0[0], hi = lo;
  for (int k = 1; k < n; ++k) {
    const Vec d = x[k] - x0[k];
    lo = lo.cwiseMin(d);
    hi = hi.cwiseMax(d);
  }
  const Vec centre = 0.5 * (lo + hi);
  for (int k = 0; k < n; ++k)
    if ((x[k] - x0[k] - centre).squaredNorm() > limit2) return true;
  return false;
}

}  // namespace nscd::detail
