// SPDX-License-Identifier: GPL-3.0-or-later
//
// nscd::NeighbourSearch -- candidate contact pairs for the NSCD grain engine.
//
// Candidate pairs come from a CGAL regular (weighted Delaunay) triangulation of the
// grain centres (weight (r + (alert + skin)/2)^2, periodic image copies near periodic
// faces).  Its edges alone are not complete (a pair within the threshold need not be an
// edge; hidden or displaced weighted points have no usable edges), so the set is
// completed by a bounded breadth-first walk on the filtered edges from each grain's
// power-cell "anchor", which is provably complete (argument in NeighbourSearch.cpp) and
// costs well under the triangulation build.  The set is
// built with threshold (alert + skin) and cached; it is rebuilt only when the grains'
// displacements since the last build do not all lie within skin/2 of zero, nor within
// skin/2 of the centre of their bounding box (a Verlet list that a cloud moving as a whole
// keeps), or when n, the radii, the alert distance or the periodic box changed.  CGAL is
// hidden behind a pimpl.
#ifndef NSCD_NEIGHBOURSEARCH_HPP
#define NSCD_NEIGHBOURSEARCH_HPP

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace nscd {

// A candidate pair (i, j).  The position of j used is x_j + image * L (componentwise,
// L = hi - lo of the periodic box; image is zero along non-periodic axes), with x_j the
// position exactly as passed to update() (not wrapped).  Always i <= j:
//  - image zero: i < j;
//  - image non-zero: i < j, or i == j (a grain near its own periodic image, which needs a
//    period below 2 r + alert + skin) with image lexicographically positive.
// Each contact appears once: (j, i, -image) is never listed together with (i, j, image).
// In a period shorter than about 2 (2 rmax + alert + skin) the same (i, j) may appear with
// several different images; each is a separate contact.
template<int Dim>
struct CandidatePair {
    int i, j;
    std::array<int, Dim> image;
};

// Periodicity along any subset of axes; lo/hi are only used on periodic axes.  Any period
// length is supported (image copies are generated as far as needed), but the cost grows
// like (cutoff / period)^(number of periodic axes) when the period is shorter than
// 3 (rmax + (alert + skin)/2); update() throws if the copies would exceed ~64 n + 2e5 points.
template<int Dim>
struct PeriodicBox {
    std::array<bool, Dim> periodic{};
    std::array<double, Dim> lo{}, hi{};
};

// Diagnostics of the last rebuild (additive to the required interface).
struct NeighbourSearchStats {
    double triangulationSeconds = 0.0;  // copies + spatial sort + regular triangulation
    double scanSeconds = 0.0;           // edge scan, anchors, bounded walks, pair tests
    int nPoints = 0;                    // grains + periodic image copies triangulated
    int nHidden = 0;                    // points hidden in the regular triangulation
    int nNotOwnCell = 0;                // points whose anchor had to be searched
    long long nEdges = 0;               // finite edges of the triangulation
    long long nIndirectPairs = 0;       // candidate pairs that are NOT triangulation edges
                                        // (found only by the completing walk)
};

template<int Dim>
class NeighbourSearch {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    // skin: Verlet skin distance, must be > 0 (and finite); throws std::invalid_argument otherwise.
    explicit NeighbourSearch(double skin);
    ~NeighbourSearch();
    NeighbourSearch(const NeighbourSearch&) = delete;
    NeighbourSearch& operator=(const NeighbourSearch&) = delete;
    NeighbourSearch(NeighbourSearch&&) noexcept;
    NeighbourSearch& operator=(NeighbourSearch&&) noexcept;

    // Periodic box; forces a rebuild at the next update().  Throws std::invalid_argument if
    // hi <= lo on a periodic axis.
    void setPeriodicBox(const PeriodicBox<Dim>&);

    // positions/radii of n grains; alert >= 0.  Afterwards every pair with
    // gap (dist - ri - rj) <= alert is in candidates().  Rebuilds only when the
    // displacements since the last build leave skin/2 of both zero and their bounding box's
    // centre (or n/radii/alert/box changed); returns true if rebuilt.  Positions on periodic
    // axes may lie outside [lo, hi); they are wrapped internally and the image shifts refer
    // to the positions as given.
    // Throws std::invalid_argument for n < 0, negative alert, negative/non-finite radius,
    // non-finite position, or a periodic period too small for the search (see .cpp).
    bool update(const Vec* positions, const double* radii, int n, double alert);

    // Superset of the pairs with gap <= alert (built with threshold alert + skin).
    const std::vector<CandidatePair<Dim>>& candidates() const;

    // Moves the list of the last rebuild out, for a caller that keeps it in a form of
    // its own: candidates() is then empty until update() rebuilds (returns true); an
    // update() that does not rebuild means the list taken is still valid.
    std::vector<CandidatePair<Dim>> takeCandidates();

    int nRebuilds() const;

    double skin() const;

    const NeighbourSearchStats& stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Brute-force reference, O(n^2) (times the number of periodic images checked), for tests:
// all pairs with gap <= alert, periodic images included, same conventions as CandidatePair.
template<int Dim>
std::vector<CandidatePair<Dim>> bruteForcePairs(const Eigen::Matrix<double, Dim, 1>* x,
                                                const double* r, int n, double alert,
                                                const PeriodicBox<Dim>& box);

// Cell-list reference (O(n) for bounded size ratio), same output as bruteForcePairs up to
// ordering; used by tests at sizes where O(n^2) is too slow.
template<int Dim>
std::vector<CandidatePair<Dim>> cellListPairs(const Eigen::Matrix<double, Dim, 1>* x,
                                              const double* r, int n, double alert,
                                              const PeriodicBox<Dim>& box);

extern template class NeighbourSearch<2>;
extern template class NeighbourSearch<3>;

}  // namespace nscd

#endif  // NSCD_NEIGHBOURSEARCH_HPP
