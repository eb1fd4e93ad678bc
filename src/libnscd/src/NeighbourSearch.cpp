// SPDX-License-Identifier: GPL-3.0-or-later
//
// nscd::NeighbourSearch -- implementation (CGAL regular triangulation + certified walk).
//
// ---------------------------------------------------------------------------------------
// Design and completeness argument
// ---------------------------------------------------------------------------------------
// Let t = alert + skin be the build threshold.  Grain k gets the inflated radius
// R_k = r_k + t/2 and the weighted point (p_k, R_k^2); B_k is the closed ball of radius R_k.
// Then gap(i, j) <= t  <=>  |p_i - p_j| <= R_i + R_j  <=>  B_i and B_j intersect.
// pow_k(x) = |x - p_k|^2 - R_k^2 is the power of x; V_k = {x : pow_k(x) <= pow_l(x) for all l}
// the power cell.  The regular triangulation T of the weighted points is dual to the
// power diagram: two vertices whose cells share a point are connected in T (in a
// degenerate configuration several cells share a point; the vertices concerned span a
// face of the lifted lower hull, which T triangulates, so they are connected through T's
// edges among themselves).
//
// Edges of T alone are NOT complete: two intersecting balls B_i, B_j need not have adjacent
// power cells (a third grain can cover the whole radical hyperplane of i and j), and a
// grain may be hidden (empty cell, e.g. duplicate positions) or may not lie in its own cell.
// We therefore use T only as a graph to walk on and prove completeness of a bounded walk:
//
//  * G = edges (u, v) of T with |p_u - p_v| <= R_u + R_v (the filtered candidate edges).
//  * anchor(q) = the vertex whose power cell contains p_q (a greedy descent of the power
//    distance on T's vertex graph, exact predicates; it is q itself in the usual case).
//    pow_anchor(q)(p_q) <= pow_q(p_q) = -R_q^2 < 0, so p_q lies in B_anchor(q).
//  * Claim: if B_i and B_j intersect, then anchor(i) and anchor(j) are connected in G
//    through vertices k whose ball B_k meets the segment S = [p_i, p_j].
//    Proof: S is covered by B_i u B_j (|S| <= R_i + R_j).  Walk along S from p_i to p_j and
//    list the power cells met: V_{k0} with k0 = anchor(i), ..., V_{km} with km = anchor(j).
//    Every x in S lies in some V_k, and pow_k(x) <= min(pow_i(x), pow_j(x)) <= 0, so x is
//    in B_k: every listed k meets S.  Two consecutive cells share a point x of S, so their
//    vertices are connected in T, and x lies in both balls, so the connecting edges pass
//    the G filter.  (For the cells meeting at a degenerate point x, all of them have equal
//    power <= 0 at x, hence all pairwise-intersecting balls, so T's edges among them are
//    in G too.)  QED.
//  * Since |S| <= R_i + R_j <= R_i + Rmax, every vertex k on such a chain satisfies
//    |p_k - p_i| <= R_k + R_i + Rmax.  So a breadth-first search from anchor(i) in G,
//    restricted to vertices with |p_k - p_i| <= R_k + R_i + Rmax, reaches anchor(j) for every
//    partner j; testing every point anchored at a visited vertex finds all of i's pairs.
//    Every point has exactly one anchor, so no pair is tested twice from one side; each
//    pair is kept from its canonical side only, so there are no duplicates.
//  This is exact up to floating-point slack in the G filter and the BFS bound (both
//  inflated by a relative 1e-9; the final filter uses gap <= t, and since every pair with
//  gap <= alert at call time had gap <= t - skin + skin at build time there is a full
//  margin for rounding).  In a physical packing almost every grain is its own anchor, the
//  BFS visits the grains within ~3R of p_i, and the cost is linear in n.
//
// Periodicity (image copies): positions are wrapped into [lo, hi) on periodic axes
// (x = w + k L), and copies w_j + s L (s != 0, |s| as large as needed, so small periods
// are supported) are added for every shifted position within D = 3 Rmax of the box.  All
// cells, chains, BFS vertices and anchors used for an original grain i lie within 3 Rmax
// of p_i (chain vertices: within R_k <= Rmax of a point of S, |S| <= 2 Rmax; anchors of
// partner points: within R_max of the partner point), and the power diagram of the finite
// copied set coincides with the infinite periodic one there, because the minimiser of the
// power at any such point lies within Rmax of it and is therefore present.  Only
// originals start a BFS; a pair (original i, copy (j, s)) maps to
// CandidatePair{i, j, s + k_i - k_j} (image w.r.t. the positions as given).
//
// Verlet cache: the set is built with threshold alert + skin and kept while all grains'
// displacements since the last build lie within skin/2 of a common reference, zero or the
// centre of their bounding box (then every pair's gap changed by at most skin;
// detail::movedBeyondHalfSkin), and n, the radii, alert and the box are unchanged.
// ---------------------------------------------------------------------------------------

#include "nscd/NeighbourSearch.hpp"

#include "VerletCriterion.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace nscd {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct VInfo {
    int idx = -1;
};

// Readable property map: point q of a flat coordinate array, built on access.
template<int Dim>
struct XyzMap {
    const double* xyz;
    using key_type = int;
    using value_type = std::conditional_t<Dim == 2, K::Point_2, K::Point_3>;
    using reference = value_type;
    using category = boost::readable_property_map_tag;
    friend value_type get(const XyzMap& m, int q) {
        const double* p = m.xyz + static_cast<std::size_t>(q) * Dim;
        if constexpr (Dim == 2) return value_type(p[0], p[1]);
        else return value_type(p[0], p[1], p[2]);
    }
};

// The triangulation of the (copied) point set; returns T's finite edges as pairs of
// point indices, and which points are vertices (not hidden).
template<int Dim>
struct Tri;

template<>
struct Tri<2> {
    using Vbb = CGAL::Regular_triangulation_vertex_base_2<K>;
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<VInfo, K, Vbb>;
    using Fb = CGAL::Regular_triangulation_face_base_2<K>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
    using RT = CGAL::Regular_triangulation_2<K, Tds>;
    using BP = K::Point_2;
    using WP = K::Weighted_point_2;

    // xyz: N points; weight of q = R[q]^2
    static void build(const double* xyz, const double* R, std::size_t N, std::vector<int>& order,
                      std::vector<char>& isVertex, std::vector<std::pair<int, int>>& edges) {
        std::vector<BP> pts;
        pts.reserve(N);
        for (std::size_t q = 0; q < N; ++q) pts.emplace_back(xyz[2 * q], xyz[2 * q + 1]);
        std::vector<std::size_t> idx(N);
        std::iota(idx.begin(), idx.end(), std::size_t(0));
        using Pmap = CGAL::Pointer_property_map<BP>::type;
        using Traits = CGAL::Spatial_sort_traits_adapter_2<K, Pmap>;
        CGAL::spatial_sort(idx.begin(), idx.end(), Traits(CGAL::make_property_map(pts)));
        order.assign(idx.begin(), idx.end());
        RT rt;
        RT::Face_handle hint;
        for (int q : order) {
            RT::Vertex_handle v = rt.insert(WP(pts[q], R[q] * R[q]), hint);
            if (v != RT::Vertex_handle()) {
                if (v->info().idx < 0) v->info().idx = q;  // not an existing duplicate
                hint = v->face();
            }
        }
        isVertex.assign(N, 0);
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
            if (!v->is_hidden()) isVertex[v->info().idx] = 1;
        edges.clear();
        edges.reserve(3 * N);
        for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
            const auto f = e->first;
            const int i = e->second;
            edges.emplace_back(f->vertex(RT::cw(i))->info().idx, f->vertex(RT::ccw(i))->info().idx);
        }
    }

    // true if power distance of p to a is smaller than to b (exact predicate)
    static bool closer(const double* p, const double* a, double wa, const double* b, double wb) {
        static const K::Compare_power_distance_2 cmp{};
        return cmp(BP(p[0], p[1]), WP(BP(a[0], a[1]), wa), WP(BP(b[0], b[1]), wb)) == CGAL::SMALLER;
    }
};

// Cell of the regular triangulation that discards hidden points without the
// per-cell std::list that CGAL's Regular_triangulation_cell_base_3 carries even
// under Discard_hidden_points: 72 instead of 96 bytes per cell, ~6.5 cells per
// grain, and the triangulation is the largest allocation of a rebuild.
template<class GT, class Cb = CGAL::Triangulation_cell_base_3<GT>>
class CompactRegularCell : public Cb {
public:
    using Vertex_handle = typename Cb::Vertex_handle;
    using Cell_handle = typename Cb::Cell_handle;
    using Geom_traits = GT;
    using Point_3 = typename GT::Point_3;
    using Point = typename GT::Weighted_point_3;
    using Point_iterator = Point*;
    using Point_const_iterator = const Point*;

    template<class TDS2>
    struct Rebind_TDS {
        using Cb2 = typename Cb::template Rebind_TDS<TDS2>::Other;
        using Other = CompactRegularCell<GT, Cb2>;
    };

    CompactRegularCell() : Cb() {}
    CompactRegularCell(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3)
        : Cb(v0, v1, v2, v3) {}
    CompactRegularCell(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3, Cell_handle n0,
                       Cell_handle n1, Cell_handle n2, Cell_handle n3)
        : Cb(v0, v1, v2, v3, n0, n1, n2, n3) {}

    Point_iterator hidden_points_begin() { return nullptr; }
    Point_iterator hidden_points_end() { return nullptr; }
    Point_const_iterator hidden_points_begin() const { return nullptr; }
    Point_const_iterator hidden_points_end() const { return nullptr; }
    void hide_point(const Point&) {}
    void unhide_point(Point_iterator) {}

    template<class GT_>
    Point_3 weighted_circumcenter(const GT_& gt) const {
        return gt.construct_weighted_circumcenter_3_object()(this->vertex(0)->point(), this->vertex(1)->point(),
                                                             this->vertex(2)->point(), this->vertex(3)->point());
    }
    Point_3 weighted_circumcenter() const { return weighted_circumcenter(Geom_traits()); }
};

template<>
struct Tri<3> {
    using Vbb = CGAL::Regular_triangulation_vertex_base_3<K>;
    using Vb = CGAL::Triangulation_vertex_base_with_info_3<VInfo, K, Vbb>;
    using Cb = CompactRegularCell<K>;
    using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
    using RT = CGAL::Regular_triangulation_3<K, Tds>;
    using BP = K::Point_3;
    using WP = K::Weighted_point_3;

    static void build(const double* xyz, const double* R, std::size_t N, std::vector<int>& order,
                      std::vector<char>& isVertex, std::vector<std::pair<int, int>>& edges) {
        // sorted through a map that reads the coordinates in place (no copy of the points)
        order.resize(N);
        std::iota(order.begin(), order.end(), 0);
        using Traits = CGAL::Spatial_sort_traits_adapter_3<K, XyzMap<3>>;
        CGAL::spatial_sort(order.begin(), order.end(), Traits(XyzMap<3>{xyz}));
        RT rt;
        RT::Cell_handle hint;
        for (int q : order) {
            const WP wp(BP(xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2]), R[q] * R[q]);
            RT::Locate_type lt;
            int li, lj;
            RT::Cell_handle c = rt.locate(wp, lt, li, lj, hint);
            RT::Vertex_handle v = rt.insert(wp, lt, c, li, lj);
            if (v != RT::Vertex_handle()) {
                if (v->info().idx < 0) v->info().idx = q;  // not an existing duplicate
                hint = v->cell();
            } else {
                hint = c;  // hidden: nothing changed
            }
        }
        isVertex.assign(N, 0);
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
            isVertex[v->info().idx] = 1;
        // A guess that falls short would double the buffer beside the triangulation.
        // In dimension 3 the triangulation (infinite vertex and cells included) is a
        // 3-sphere: V - E + F - C = 0 with F = 2C, so E = V + C bounds the finite edges
        // (over by the hull vertices only), in O(1); counting them would walk all cells.
        std::vector<std::pair<int, int>>().swap(edges);
        edges.reserve(rt.dimension() == 3 ? rt.number_of_vertices() + 1 + rt.tds().number_of_cells()
                                          : rt.number_of_finite_edges());
        for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
            const auto c = e->first;
            edges.emplace_back(c->vertex(e->second)->info().idx, c->vertex(e->third)->info().idx);
        }
    }

    static bool closer(const double* p, const double* a, double wa, const double* b, double wb) {
        static const K::Compare_power_distance_3 cmp{};
        return cmp(BP(p[0], p[1], p[2]), WP(BP(a[0], a[1], a[2]), wa), WP(BP(b[0], b[1], b[2]), wb)) ==
               CGAL::SMALLER;
    }
};

template<int Dim>
bool lexPositive(const std::array<int, Dim>& s) {
    for (int k = 0; k < Dim; ++k) {
        if (s[k] > 0) return true;
        if (s[k] < 0) return false;
    }
    return false;
}

template<int Dim>
bool isZero(const std::array<int, Dim>& s) {
    for (int k = 0; k < Dim; ++k)
        if (s[k] != 0) return false;
    return true;
}

template<int Dim>
void checkBox(const PeriodicBox<Dim>& box) {
    for (int k = 0; k < Dim; ++k) {
        if (!box.periodic[k]) continue;
        if (!std::isfinite(box.lo[k]) || !std::isfinite(box.hi[k]) || !(box.hi[k] > box.lo[k]))
            throw std::invalid_argument("nscd::NeighbourSearch: periodic axis " + std::to_string(k) +
                                        " needs finite lo < hi");
    }
}

template<int Dim>
void checkInput(const Eigen::Matrix<double, Dim, 1>* x, const double* r, int n, double alert) {
    if (n < 0) throw std::invalid_argument("nscd::NeighbourSearch: n < 0");
    if (!(alert >= 0.0) || !std::isfinite(alert))
        throw std::invalid_argument("nscd::NeighbourSearch: alert must be finite and >= 0");
    if (n > 0 && (x == nullptr || r == nullptr))
        throw std::invalid_argument("nscd::NeighbourSearch: null positions or radii");
    for (int i = 0; i < n; ++i) {
        if (!(r[i] >= 0.0) || !std::isfinite(r[i]))
            throw std::invalid_argument("nscd::NeighbourSearch: radius must be finite and >= 0");
        for (int k = 0; k < Dim; ++k)
            if (!std::isfinite(x[i][k])) throw std::invalid_argument("nscd::NeighbourSearch: non-finite position");
    }
}

// Original points (wrapped) followed by periodic image copies within `margin` of the box.
// Without periodicity the points are the positions as given, read in place (no copy:
// the copies would sit beside the triangulation, 52 B per grain in 3D).
template<int Dim>
struct PointSet {
    int n = 0;                                // originals: point q < n is grain q
    const double* base = nullptr;             // N*Dim coordinates: xyz, or the positions
    std::vector<double> xyz;                  // periodic only: N*Dim (originals wrapped, then copies)
    std::vector<int> copyGrain;               // per copy q >= n: its grain
    std::vector<std::array<int, Dim>> copyShift;  // per copy: shift s
    std::vector<std::array<int, Dim>> wrap;   // periodic only, n: k_i with x_i = w_i + k_i L
    int N() const { return n + static_cast<int>(copyGrain.size()); }
    const double* p(int q) const { return base + static_cast<std::size_t>(q) * Dim; }
    int grain(int q) const { return q < n ? q : copyGrain[q - n]; }
    std::array<int, Dim> shift(int q) const { return q < n ? std::array<int, Dim>{} : copyShift[q - n]; }
    std::array<int, Dim> wrapOf(int i) const { return wrap.empty() ? std::array<int, Dim>{} : wrap[i]; }
};

template<int Dim>
void makePointSet(const Eigen::Matrix<double, Dim, 1>* x, int n, const PeriodicBox<Dim>& box, double margin,
                  PointSet<Dim>& ps) {
    ps.n = n;
    ps.copyGrain.clear();
    ps.copyShift.clear();
    std::array<double, Dim> L{};
    bool anyPeriodic = false;
    for (int k = 0; k < Dim; ++k)
        if (box.periodic[k]) {
            L[k] = box.hi[k] - box.lo[k];
            anyPeriodic = true;
        }
    static_assert(sizeof(Eigen::Matrix<double, Dim, 1>) == Dim * sizeof(double), "positions must be packed");
    if (!anyPeriodic) {
        std::vector<double>().swap(ps.xyz);
        std::vector<std::array<int, Dim>>().swap(ps.wrap);
        ps.base = n > 0 ? x[0].data() : nullptr;
        return;
    }
    ps.xyz.assign(static_cast<std::size_t>(n) * Dim, 0.0);
    ps.wrap.assign(n, std::array<int, Dim>{});
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < Dim; ++k) {
            double v = x[i][k];
            if (box.periodic[k]) {
                const double f = std::floor((v - box.lo[k]) / L[k]);
                if (std::abs(f) > 1e9)
                    throw std::invalid_argument("nscd::NeighbourSearch: position too many periods away from the box");
                ps.wrap[i][k] = static_cast<int>(f);
                v -= f * L[k];
            }
            ps.xyz[static_cast<std::size_t>(i) * Dim + k] = v;
        }
    }
    const std::size_t limit = 64 * static_cast<std::size_t>(n) + 200000;
    std::array<int, Dim> smin{}, smax{}, s{};
    for (int i = 0; i < n; ++i) {
        std::array<double, Dim> w;  // copy: ps.xyz grows below
        for (int k = 0; k < Dim; ++k) w[k] = ps.xyz[static_cast<std::size_t>(i) * Dim + k];
        double count = 1.0;
        for (int k = 0; k < Dim; ++k) {
            if (!box.periodic[k]) {
                smin[k] = smax[k] = 0;
                continue;
            }
            const double fmin = std::ceil((box.lo[k] - margin - w[k]) / L[k]);
            const double fmax = std::floor((box.hi[k] + margin - w[k]) / L[k]);
            count *= std::max(1.0, fmax - fmin + 1.0);
            if (!(count < static_cast<double>(limit)))
                throw std::invalid_argument(
                    "nscd::NeighbourSearch: periodic period far too small for the grain size + alert + skin");
            smin[k] = static_cast<int>(fmin);
            smax[k] = static_cast<int>(fmax);
            smin[k] = std::min(smin[k], 0);
            smax[k] = std::max(smax[k], 0);
        }
        s = smin;
        while (true) {
            if (!isZero<Dim>(s)) {
                ps.copyGrain.push_back(i);
                ps.copyShift.push_back(s);
                for (int k = 0; k < Dim; ++k) ps.xyz.push_back(w[k] + (box.periodic[k] ? s[k] * L[k] : 0.0));
                if (ps.copyGrain.size() + n > limit)
                    throw std::invalid_argument(
                        "nscd::NeighbourSearch: periodic period far too small for the grain size + alert + skin");
            }
            int k = 0;
            for (; k < Dim; ++k) {
                if (s[k] < smax[k]) {
                    ++s[k];
                    break;
                }
                s[k] = smin[k];
            }
            if (k == Dim) break;
        }
    }
    ps.base = ps.xyz.data();
}

template<int Dim>
double dist2(const double* a, const double* b) {
    double d2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
        const double d = a[k] - b[k];
        d2 += d * d;
    }
    return d2;
}

// Emit the pair (original i, point q) if within threshold and canonical.
template<int Dim>
inline bool emitPair(const PointSet<Dim>& ps, const double* r, int i, int q, double thr,
                     std::vector<CandidatePair<Dim>>& out) {
    const int j = ps.grain(q);
    if (j < i || q == i) return false;  // j < i: found from j's side
    const double d = std::sqrt(dist2<Dim>(ps.p(i), ps.p(q)));
    if (d - r[i] - r[j] > thr) return false;
    CandidatePair<Dim> c;
    c.i = i;
    c.j = j;
    const std::array<int, Dim> s = ps.shift(q), wi = ps.wrapOf(i), wj = ps.wrapOf(j);
    for (int k = 0; k < Dim; ++k) c.image[k] = s[k] + wi[k] - wj[k];
    if (j == i && !lexPositive<Dim>(c.image)) return false;
    out.push_back(c);
    return true;
}

// CSR adjacency from an edge list over N nodes
struct Csr {
    std::vector<int> start, adj;
    void build(int N, const std::vector<std::pair<int, int>>& edges, const std::vector<char>* keep) {
        start.assign(static_cast<std::size_t>(N) + 1, 0);
        for (std::size_t e = 0; e < edges.size(); ++e) {
            if (keep && !(*keep)[e]) continue;
            ++start[edges[e].first + 1];
            ++start[edges[e].second + 1];
        }
        for (int q = 0; q < N; ++q) start[q + 1] += start[q];
        adj.resize(start[N]);
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::size_t e = 0; e < edges.size(); ++e) {
            if (keep && !(*keep)[e]) continue;
            adj[fill[edges[e].first]++] = edges[e].second;
            adj[fill[edges[e].second]++] = edges[e].first;
        }
    }
};

}  // namespace

// ---------------------------------------------------------------------------------------
template<int Dim>
struct NeighbourSearch<Dim>::Impl {
    double skin;
    PeriodicBox<Dim> box{};
    bool boxChanged = true;
    bool built = false;
    int n = -1;
    double alert = -1.0;
    std::vector<Vec> x0;
    std::vector<double> r0;
    std::vector<CandidatePair<Dim>> pairs;
    int nRebuilds = 0;
    NeighbourSearchStats stats;

    // work arrays kept between builds
    PointSet<Dim> ps;
    std::vector<double> R;  // inflated radii; the weights are R^2, computed where used
    std::vector<int> order, anchor, stamp, queue;
    std::vector<char> isVertex, keep, notOwn;
    std::vector<std::pair<int, int>> edges;
    Csr full, g, anchored;

    void build(const Vec* x, const double* r, int nn, double al);
    void releaseWork() {
        auto release = [](auto& v) { std::decay_t<decltype(v)>().swap(v); };
        release(ps.xyz), release(ps.copyGrain), release(ps.copyShift), release(ps.wrap);
        ps.base = nullptr;
        release(R), release(order), release(anchor), release(stamp), release(queue);
        release(isVertex), release(keep), release(notOwn), release(edges);
        for (Csr* c : {&full, &g, &anchored}) release(c->start), release(c->adj);
    }
};

template<int Dim>
void NeighbourSearch<Dim>::Impl::build(const Vec* x, const double* r, int nn, double al) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    std::vector<CandidatePair<Dim>>().swap(pairs);  // the old list must not coexist with the triangulation
    stats = NeighbourSearchStats{};
    if (nn <= 0) return;
    const double t = al + skin;
    double rmax = 0.0;
    for (int i = 0; i < nn; ++i) rmax = std::max(rmax, r[i]);
    const double Rmax = rmax + 0.5 * t;
    const double rel = 1e-9;
    const double margin = 3.0 * Rmax * (1.0 + 1e-6);
    makePointSet<Dim>(x, nn, box, margin, ps);
    const int N = ps.N();
    R.resize(N);
    for (int q = 0; q < N; ++q) R[q] = r[ps.grain(q)] + 0.5 * t;
    Tri<Dim>::build(ps.base, R.data(), static_cast<std::size_t>(N), order, isVertex, edges);
    auto weight = [&](int q) { return R[q] * R[q]; };
    const auto t1 = Clock::now();

    // filtered graph G and the "not in its own power cell" marks (conservative, in double;
    // the anchor walk itself uses exact predicates)
    keep.assign(edges.size(), 0);
    notOwn.assign(N, 0);
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const int u = edges[e].first, v = edges[e].second;
        const double d2 = dist2<Dim>(ps.p(u), ps.p(v));
        const double s = R[u] + R[v];
        keep[e] = d2 <= s * s * (1.0 + rel);
        // pow_u(p_v) = d2 - w_u  vs  pow_v(p_v) = -w_v
        const double wu = weight(u), wv = weight(v);
        const double tol = rel * (wu + wv + d2);
        if (d2 - wu <= -wv + tol) notOwn[v] = 1;
        if (d2 - wv <= -wu + tol) notOwn[u] = 1;
    }
    stats.nPoints = N;
    stats.nEdges = static_cast<long long>(edges.size());
    for (int q = 0; q < N; ++q) {
        stats.nHidden += !isVertex[q];
        stats.nNotOwnCell += !isVertex[q] || notOwn[q];
    }
    full.build(N, edges, nullptr);
    g.build(N, edges, &keep);
    std::vector<std::pair<int, int>>().swap(edges);  // in the CSRs now; frees room for the pairs
    std::vector<char>().swap(keep);

    // anchors: the vertex whose power cell contains p_q (greedy descent on T, exact)
    anchor.assign(N, -1);
    int lastVertex = -1;
    for (int q : order)
        if (isVertex[q]) {
            lastVertex = q;
            break;
        }
    for (int q : order) {
        int v;
        if (isVertex[q]) {
            lastVertex = q;
            if (!notOwn[q]) {
                anchor[q] = q;
                continue;
            }
            v = q;
        } else {
            v = lastVertex;  // a vertex close in the spatial order
        }
        const double* pq = ps.p(q);
        while (true) {
            int best = v;
            for (int a = full.start[v]; a < full.start[v + 1]; ++a) {
                const int u = full.adj[a];
                if (Tri<Dim>::closer(pq, ps.p(u), weight(u), ps.p(best), weight(best))) best = u;
            }
            if (best == v) break;
            v = best;
        }
        anchor[q] = v;
    }
    {
        // anchored lists as a CSR (directed: vertex -> points)
        anchored.start.assign(static_cast<std::size_t>(N) + 1, 0);
        for (int q = 0; q < N; ++q) ++anchored.start[anchor[q] + 1];
        for (int q = 0; q < N; ++q) anchored.start[q + 1] += anchored.start[q];
        anchored.adj.resize(N);
        std::vector<int> fill(anchored.start.begin(), anchored.start.end() - 1);
        for (int q = 0; q < N; ++q) anchored.adj[fill[anchor[q]]++] = q;
    }

    // bounded BFS from every original grain
    stamp.assign(N, -1);
    pairs.reserve(static_cast<std::size_t>(nn) * (Dim == 3 ? 8 : 4));
    for (int i = 0; i < nn; ++i) {
        const double* pi = ps.p(i);
        const double bi = (R[i] + Rmax) * (1.0 + rel);
        queue.clear();
        const int a = anchor[i];
        stamp[a] = i;
        queue.push_back(a);
        for (std::size_t h = 0; h < queue.size(); ++h) {
            const int k = queue[h];
            for (int b = anchored.start[k]; b < anchored.start[k + 1]; ++b) {
                const int q = anchored.adj[b];
                if (emitPair<Dim>(ps, r, i, q, t, pairs)) {
                    // diagnostics: was this pair an edge of the triangulation itself?
                    bool direct = false;
                    if (isVertex[i] && isVertex[q])
                        for (int e = full.start[i]; e < full.start[i + 1] && !direct; ++e) direct = full.adj[e] == q;
                    stats.nIndirectPairs += !direct;
                }
            }
            for (int b = g.start[k]; b < g.start[k + 1]; ++b) {
                const int m = g.adj[b];
                if (stamp[m] == i) continue;
                stamp[m] = i;
                const double lim = R[m] * (1.0 + rel) + bi;
                if (dist2<Dim>(ps.p(m), pi) <= lim * lim) queue.push_back(m);
            }
        }
    }
    // Work arrays are not kept between builds: rebuilds are rare (Verlet skin) and
    // re-allocating costs far less than the ~300 B per grain they would hold
    // during every step in between.
    releaseWork();
    if (pairs.capacity() > pairs.size() + pairs.size() / 8) pairs.shrink_to_fit();
    const auto t2 = Clock::now();
    stats.triangulationSeconds = std::chrono::duration<double>(t1 - t0).count();
    stats.scanSeconds = std::chrono::duration<double>(t2 - t1).count();
}

template<int Dim>
NeighbourSearch<Dim>::NeighbourSearch(double skin) : impl_(new Impl) {
    if (!(skin > 0.0) || !std::isfinite(skin))
        throw std::invalid_argument("nscd::NeighbourSearch: skin must be finite and > 0");
    impl_->skin = skin;
}

template<int Dim>
NeighbourSearch<Dim>::~NeighbourSearch() = default;
template<int Dim>
NeighbourSearch<Dim>::NeighbourSearch(NeighbourSearch&&) noexcept = default;
template<int Dim>
NeighbourSearch<Dim>& NeighbourSearch<Dim>::operator=(NeighbourSearch&&) noexcept = default;

template<int Dim>
void NeighbourSearch<Dim>::setPeriodicBox(const PeriodicBox<Dim>& box) {
    checkBox<Dim>(box);
    impl_->box = box;
    impl_->boxChanged = true;
}

template<int Dim>
bool NeighbourSearch<Dim>::update(const Vec* positions, const double* radii, int n, double alert) {
    checkInput<Dim>(positions, radii, n, alert);
    Impl& m = *impl_;
    bool rebuild = !m.built || m.boxChanged || n != m.n || alert != m.alert;
    if (!rebuild && !std::equal(radii, radii + n, m.r0.begin())) rebuild = true;
    if (!rebuild) rebuild = detail::movedBeyondHalfSkin(positions, m.x0.data(), n, m.skin);
    if (!rebuild) return false;
    try {
        m.build(positions, radii, n, alert);
    } catch (...) {
        m.releaseWork();
        m.built = false;  // never serve a stale or partial set
        m.pairs.clear();
        throw;
    }
    m.x0.assign(positions, positions + n);
    m.r0.assign(radii, radii + n);
    m.n = n;
    m.alert = alert;
    m.boxChanged = false;
    m.built = true;
    ++m.nRebuilds;
    return true;
}

template<int Dim>
const std::vector<CandidatePair<Dim>>& NeighbourSearch<Dim>::candidates() const {
    return impl_->pairs;
}

template<int Dim>
std::vector<CandidatePair<Dim>> NeighbourSearch<Dim>::takeCandidates() {
    std::vector<CandidatePair<Dim>> out;
    out.swap(impl_->pairs);
    return out;
}

template<int Dim>
int NeighbourSearch<Dim>::nRebuilds() const {
    return impl_->nRebuilds;
}

template<int Dim>
double NeighbourSearch<Dim>::skin() const {
    return impl_->skin;
}

template<int Dim>
const NeighbourSearchStats& NeighbourSearch<Dim>::stats() const {
    return impl_->stats;
}

// ---------------------------------------------------------------------------------------
// References
// ---------------------------------------------------------------------------------------
template<int Dim>
std::vector<CandidatePair<Dim>> bruteForcePairs(const Eigen::Matrix<double, Dim, 1>* x, const double* r, int n,
                                                double alert, const PeriodicBox<Dim>& box) {
    checkBox<Dim>(box);
    checkInput<Dim>(x, r, n, alert);
    std::vector<CandidatePair<Dim>> out;
    std::array<double, Dim> L{};
    for (int k = 0; k < Dim; ++k) L[k] = box.periodic[k] ? box.hi[k] - box.lo[k] : 0.0;
    std::array<int, Dim> smin{}, smax{}, s{};
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            const double c = r[i] + r[j] + alert;
            const Eigen::Matrix<double, Dim, 1> d = x[j] - x[i];
            bool empty = false;
            for (int k = 0; k < Dim; ++k) {
                if (box.periodic[k]) {
                    smin[k] = static_cast<int>(std::ceil((-c - d[k]) / L[k]));
                    smax[k] = static_cast<int>(std::floor((c - d[k]) / L[k]));
                } else {
                    smin[k] = smax[k] = 0;
                }
                if (smin[k] > smax[k]) empty = true;
            }
            if (empty) continue;
            s = smin;
            while (true) {
                const bool zero = isZero<Dim>(s);
                if ((i < j || (!zero && lexPositive<Dim>(s)))) {
                    double d2 = 0.0;
                    for (int k = 0; k < Dim; ++k) {
                        const double dk = d[k] + s[k] * L[k];
                        d2 += dk * dk;
                    }
                    if (std::sqrt(d2) - r[i] - r[j] <= alert) out.push_back(CandidatePair<Dim>{i, j, s});
                }
                int k = 0;
                for (; k < Dim; ++k) {
                    if (s[k] < smax[k]) {
                        ++s[k];
                        break;
                    }
                    s[k] = smin[k];
                }
                if (k == Dim) break;
            }
        }
    return out;
}

template<int Dim>
std::vector<CandidatePair<Dim>> cellListPairs(const Eigen::Matrix<double, Dim, 1>* x, const double* r, int n,
                                              double alert, const PeriodicBox<Dim>& box) {
    checkBox<Dim>(box);
    checkInput<Dim>(x, r, n, alert);
    std::vector<CandidatePair<Dim>> out;
    if (n <= 0) return out;
    double rmax = 0.0;
    for (int i = 0; i < n; ++i) rmax = std::max(rmax, r[i]);
    double cell = 2.0 * rmax + alert;  // largest centre distance of a pair
    PointSet<Dim> ps;
    makePointSet<Dim>(x, n, box, cell * (1.0 + 1e-9), ps);
    const int N = ps.N();
    // hash grid on cell indices; guard against a zero cell size
    double extent = 0.0;
    for (int q = 0; q < N; ++q)
        for (int k = 0; k < Dim; ++k) extent = std::max(extent, std::abs(ps.p(q)[k]));
    cell = std::max(cell, 1e-12 * std::max(extent, 1.0));
    cell = std::max(cell, 2.0 * std::max(extent, 1.0) / 1e6);  // keep cell indices within 21 bits
    auto key = [](const std::array<std::int64_t, Dim>& c) {
        std::uint64_t h = 0;
        for (int k = 0; k < Dim; ++k) h = (h << 21) ^ static_cast<std::uint64_t>(c[k] + (1 << 20));
        return h;
    };
    std::vector<std::array<std::int64_t, Dim>> cid(N);
    std::unordered_map<std::uint64_t, std::vector<int>> grid;
    grid.reserve(2 * static_cast<std::size_t>(N));
    for (int q = 0; q < N; ++q) {
        for (int k = 0; k < Dim; ++k) cid[q][k] = static_cast<std::int64_t>(std::floor(ps.p(q)[k] / cell));
        grid[key(cid[q])].push_back(q);
    }
    std::array<std::int64_t, Dim> c{};
    for (int i = 0; i < n; ++i) {
        std::array<int, Dim> o;
        o.fill(-1);
        while (true) {
            for (int k = 0; k < Dim; ++k) c[k] = cid[i][k] + o[k];
            auto it = grid.find(key(c));
            if (it != grid.end())
                for (int q : it->second) emitPair<Dim>(ps, r, i, q, alert, out);
            int k = 0;
            for (; k < Dim; ++k) {
                if (o[k] < 1) {
                    ++o[k];
                    break;
                }
                o[k] = -1;
            }
            if (k == Dim) break;
        }
    }
    return out;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;
template std::vector<CandidatePair<2>> bruteForcePairs<2>(const Eigen::Matrix<double, 2, 1>*, const double*, int,
                                                          double, const PeriodicBox<2>&);
template std::vector<CandidatePair<3>> bruteForcePairs<3>(const Eigen::Matrix<double, 3, 1>*, const double*, int,
                                                          double, const PeriodicBox<3>&);
template std::vector<CandidatePair<2>> cellListPairs<2>(const Eigen::Matrix<double, 2, 1>*, const double*, int,
                                                        double, const PeriodicBox<2>&);
template std::vector<CandidatePair<3>> cellListPairs<3>(const Eigen::Matrix<double, 3, 1>*, const double*, int,
                                                        double, const PeriodicBox<3>&);

}  // namespace nscd
