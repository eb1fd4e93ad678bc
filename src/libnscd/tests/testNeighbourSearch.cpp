// SPDX-License-Identifier: GPL-3.0-or-later
//
// Property tests for nscd::NeighbourSearch: the candidate set must contain every pair the
// O(n^2) brute force finds within the alert distance, without duplicates and without pairs
// beyond alert + skin; the Verlet cache must stay complete under moves below skin/2 and be
// rebuilt after a move beyond skin/2.  Degenerate inputs (n = 0, 1, collinear, coplanar,
// duplicate positions, hidden weighted points, tiny periods) are covered explicitly.

#include "nscd/NeighbourSearch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace {

using nscd::bruteForcePairs;
using nscd::CandidatePair;
using nscd::cellListPairs;
using nscd::NeighbourSearch;
using nscd::PeriodicBox;

template<int D>
using Vec = Eigen::Matrix<double, D, 1>;

template<int D>
using Key = std::tuple<int, int, std::array<int, D>>;

template<int D>
Key<D> key(const CandidatePair<D>& c) {
    return Key<D>(c.i, c.j, c.image);
}

template<int D>
std::string str(const CandidatePair<D>& c) {
    std::ostringstream s;
    s << "(" << c.i << "," << c.j << ",[";
    for (int k = 0; k < D; ++k) s << (k ? "," : "") << c.image[k];
    s << "])";
    return s.str();
}

template<int D>
double gapOf(const CandidatePair<D>& c, const Vec<D>* x, const double* r, const PeriodicBox<D>& box) {
    Vec<D> d = x[c.j] - x[c.i];
    for (int k = 0; k < D; ++k)
        if (box.periodic[k]) d[k] += c.image[k] * (box.hi[k] - box.lo[k]);
    return d.norm() - r[c.i] - r[c.j];
}

template<int D>
bool lexPos(const std::array<int, D>& s) {
    for (int k = 0; k < D; ++k) {
        if (s[k] > 0) return true;
        if (s[k] < 0) return false;
    }
    return false;
}

// every pair of `ref` is in `cand`
template<int D>
::testing::AssertionResult containsAll(const std::vector<CandidatePair<D>>& cand,
                                       const std::vector<CandidatePair<D>>& ref) {
    std::set<Key<D>> s;
    for (const auto& c : cand) s.insert(key(c));
    int missing = 0;
    std::ostringstream msg;
    for (const auto& c : ref)
        if (!s.count(key(c))) {
            if (missing < 10) msg << " " << str(c);
            ++missing;
        }
    if (missing == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << missing << " of " << ref.size() << " reference pairs missing:" << msg.str();
}

template<int D>
::testing::AssertionResult sameSet(const std::vector<CandidatePair<D>>& a, const std::vector<CandidatePair<D>>& b) {
    auto r1 = containsAll<D>(a, b);
    if (!r1) return r1;
    auto r2 = containsAll<D>(b, a);
    if (!r2) return r2;
    if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ " << a.size() << " vs " << b.size();
    return ::testing::AssertionSuccess();
}

// well-formed: indices in range, canonical orientation, no duplicates, zero image on
// non-periodic axes, gap <= maxGap
template<int D>
::testing::AssertionResult wellFormed(const std::vector<CandidatePair<D>>& cand, const Vec<D>* x, const double* r,
                                      int n, const PeriodicBox<D>& box, double maxGap) {
    std::set<Key<D>> seen;
    for (const auto& c : cand) {
        if (c.i < 0 || c.j < 0 || c.i >= n || c.j >= n)
            return ::testing::AssertionFailure() << "index out of range " << str(c);
        bool zero = true;
        for (int k = 0; k < D; ++k) {
            if (c.image[k] != 0) zero = false;
            if (!box.periodic[k] && c.image[k] != 0)
                return ::testing::AssertionFailure() << "image on a non-periodic axis " << str(c);
        }
        if (c.i > c.j) return ::testing::AssertionFailure() << "i > j " << str(c);
        if (c.i == c.j && (zero || !lexPos<D>(c.image)))
            return ::testing::AssertionFailure() << "non-canonical self pair " << str(c);
        // the mirrored pair (j, i, -image) is the same contact
        CandidatePair<D> m{c.j, c.i, c.image};
        for (int k = 0; k < D; ++k) m.image[k] = -c.image[k];
        if (seen.count(key(c)) || seen.count(key(m))) return ::testing::AssertionFailure() << "duplicate " << str(c);
        seen.insert(key(c));
        const double g = gapOf<D>(c, x, r, box);
        if (g > maxGap) return ::testing::AssertionFailure() << "pair beyond alert+skin " << str(c) << " gap " << g;
    }
    return ::testing::AssertionSuccess();
}

// ------------------------------------------------------------------------------------
// packings
// ------------------------------------------------------------------------------------
struct Packing {
    double L = 1.0;  // box side (all axes)
    double rmin = 0.0, rmax = 0.0;
};

// random sequential addition of non-overlapping grains in [0, L)^D, radii uniform in
// [rmin, rmax] sorted large first; `periodic` makes the no-overlap test periodic too.
template<int D>
void rsa(int n, double rmin, double rmax, double fill, bool periodic, std::mt19937_64& rng, std::vector<Vec<D>>& x,
         std::vector<double>& r, double& L) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    r.resize(n);
    double vol = 0.0;
    for (int i = 0; i < n; ++i) {
        r[i] = rmin + (rmax - rmin) * U(rng);
        vol += D == 2 ? M_PI * r[i] * r[i] : 4.0 / 3.0 * M_PI * r[i] * r[i] * r[i];
    }
    std::sort(r.begin(), r.end(), std::greater<double>());
    L = std::pow(vol / fill, 1.0 / D);
    const double cs = 2.0 * rmax;
    const int nc = std::max(1, static_cast<int>(L / cs));
    const double csz = L / nc;
    std::unordered_map<long long, std::vector<int>> grid;
    auto cellOf = [&](const Vec<D>& p, int k) {
        int c = static_cast<int>(std::floor(p[k] / csz));
        return std::min(std::max(c, 0), nc - 1);
    };
    auto keyOf = [&](const std::array<int, D>& c) {
        long long h = 0;
        for (int k = 0; k < D; ++k) h = h * (nc + 2) + (c[k] + 1);
        return h;
    };
    x.clear();
    std::vector<double> placedR;
    for (int i = 0; i < n; ++i) {
        bool ok = false;
        Vec<D> p;
        for (int attempt = 0; attempt < 2000 && !ok; ++attempt) {
            for (int k = 0; k < D; ++k) p[k] = L * U(rng);
            std::array<int, D> c;
            for (int k = 0; k < D; ++k) c[k] = cellOf(p, k);
            ok = true;
            std::array<int, D> o;
            o.fill(-1);
            while (ok) {
                std::array<int, D> cc;
                std::array<double, D> sh{};
                bool valid = true;
                for (int k = 0; k < D; ++k) {
                    cc[k] = c[k] + o[k];
                    if (cc[k] < 0 || cc[k] >= nc) {
                        if (!periodic) valid = false;
                        sh[k] = cc[k] < 0 ? -L : L;
                        cc[k] = (cc[k] + nc) % nc;
                    }
                }
                if (valid) {
                    auto it = grid.find(keyOf(cc));
                    if (it != grid.end())
                        for (int q : it->second) {
                            Vec<D> d = x[q] - p;
                            for (int k = 0; k < D; ++k) d[k] += sh[k];
                            if (d.norm() < r[i] + placedR[q]) {
                                ok = false;
                                break;
                            }
                        }
                }
                int k = 0;
                for (; k < D; ++k) {
                    if (o[k] < 1) {
                        ++o[k];
                        break;
                    }
                    o[k] = -1;
                }
                if (k == D) break;
            }
        }
        if (!ok) continue;  // could not place: fewer grains
        std::array<int, D> c;
        for (int k = 0; k < D; ++k) c[k] = cellOf(p, k);
        grid[keyOf(c)].push_back(static_cast<int>(x.size()));
        x.push_back(p);
        placedR.push_back(r[i]);
    }
    r = placedR;
}

// jittered lattice: spacing a = 1, radius in [rmin, rmax] (rmax + jitter <= 0.5 gives no overlap)
template<int D>
void lattice(int n, double rmin, double rmax, double jitter, std::mt19937_64& rng, std::vector<Vec<D>>& x,
             std::vector<double>& r, double& L) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const int m = static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / D)));
    L = m;
    x.clear();
    r.clear();
    std::array<int, D> c{};
    for (int i = 0; i < n; ++i) {
        int q = i;
        Vec<D> p;
        for (int k = 0; k < D; ++k) {
            c[k] = q % m;
            q /= m;
            p[k] = c[k] + 0.5 + jitter * (2.0 * U(rng) - 1.0);
        }
        x.push_back(p);
        r.push_back(rmin + (rmax - rmin) * U(rng));
    }
}

// uniform random centres (overlaps allowed: arbitrary input the engine must survive)
template<int D>
void uniform(int n, double L, double rmin, double rmax, std::mt19937_64& rng, std::vector<Vec<D>>& x,
             std::vector<double>& r) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    x.resize(n);
    r.resize(n);
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < D; ++k) x[i][k] = L * U(rng);
        r[i] = rmin + (rmax - rmin) * U(rng);
    }
}

template<int D>
PeriodicBox<D> makeBox(unsigned mask, double L) {
    PeriodicBox<D> b;
    for (int k = 0; k < D; ++k) {
        b.periodic[k] = (mask >> k) & 1u;
        b.lo[k] = 0.0;
        b.hi[k] = L;
    }
    return b;
}

// Full property check of one configuration; `ref` is the reference pair set at alert.
template<int D>
nscd::NeighbourSearchStats checkConfig(const std::vector<Vec<D>>& x0, const std::vector<double>& r,
                                       const PeriodicBox<D>& box, double alert, double skin, bool useBrute,
                                       std::mt19937_64& rng, bool verlet = true) {
    const int n = static_cast<int>(x0.size());
    std::vector<Vec<D>> x = x0;
    NeighbourSearch<D> ns(skin);
    ns.setPeriodicBox(box);
    EXPECT_TRUE(ns.update(x.data(), r.data(), n, alert));
    EXPECT_EQ(ns.nRebuilds(), 1);
    auto ref = useBrute ? bruteForcePairs<D>(x.data(), r.data(), n, alert, box)
                        : cellListPairs<D>(x.data(), r.data(), n, alert, box);
    const double tol = 1e-9 * (1.0 + box.hi[0]);
    EXPECT_TRUE(containsAll<D>(ns.candidates(), ref));
    EXPECT_TRUE(wellFormed<D>(ns.candidates(), x.data(), r.data(), n, box, alert + skin + tol));
    // the candidate set is exactly the pairs within alert + skin (it is a filtered superset)
    auto refWide = useBrute ? bruteForcePairs<D>(x.data(), r.data(), n, alert + skin, box)
                            : cellListPairs<D>(x.data(), r.data(), n, alert + skin, box);
    EXPECT_TRUE(containsAll<D>(ns.candidates(), refWide));
    const nscd::NeighbourSearchStats st = ns.stats();
    if (!verlet) return st;

    // small moves (below skin/2): no rebuild, cached set still complete
    std::normal_distribution<double> N01(0.0, 1.0);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int step = 0; step < 2; ++step) {
        for (int i = 0; i < n; ++i) {
            Vec<D> d;
            for (int k = 0; k < D; ++k) d[k] = N01(rng);
            if (d.norm() == 0.0) continue;
            // cumulative displacement from the build positions stays below skin/2
            x[i] = x0[i] + d.normalized() * (0.499 * skin * U(rng));
        }
        EXPECT_FALSE(ns.update(x.data(), r.data(), n, alert));
        EXPECT_EQ(ns.nRebuilds(), 1);
        auto refMoved = useBrute ? bruteForcePairs<D>(x.data(), r.data(), n, alert, box)
                                 : cellListPairs<D>(x.data(), r.data(), n, alert, box);
        EXPECT_TRUE(containsAll<D>(ns.candidates(), refMoved));
    }
    if (n == 0) return st;
    // one grain beyond skin/2 of both references (0 and the centre of the displacements,
    // which lie within 0.499 skin): rebuild, complete again
    x[n / 2] = x0[n / 2];
    x[n / 2][0] += 1.01 * skin;
    EXPECT_TRUE(ns.update(x.data(), r.data(), n, alert));
    EXPECT_EQ(ns.nRebuilds(), 2);
    auto refMoved = useBrute ? bruteForcePairs<D>(x.data(), r.data(), n, alert, box)
                             : cellListPairs<D>(x.data(), r.data(), n, alert, box);
    EXPECT_TRUE(containsAll<D>(ns.candidates(), refMoved));
    EXPECT_TRUE(wellFormed<D>(ns.candidates(), x.data(), r.data(), n, box, alert + skin + tol));
    return st;
}

// periodic masks exercised per dimension
template<int D>
std::vector<unsigned> masks() {
    return D == 2 ? std::vector<unsigned>{0u, 1u, 3u} : std::vector<unsigned>{0u, 1u, 5u, 7u};
}

template<int D>
void propertySweep(const std::vector<int>& sizes, bool useBrute, unsigned seed) {
    std::mt19937_64 rng(seed);
    long long refPairs = 0, indirect = 0;
    for (int n : sizes)
        for (unsigned mask : masks<D>())
            for (int kind = 0; kind < 5; ++kind) {
                std::vector<Vec<D>> x;
                std::vector<double> r;
                double L = 1.0, alert = 0.0, skin = 0.0;
                const bool periodic = mask != 0;
                std::string what;
                switch (kind) {
                    case 0:  // dense monodisperse jittered lattice (near contacts everywhere)
                        lattice<D>(n, 0.47, 0.47, 0.03, rng, x, r, L);
                        alert = 0.02;
                        skin = 0.02;
                        what = "dense mono lattice";
                        break;
                    case 1:  // dense polydisperse 1:3 (RSA, large first)
                        rsa<D>(n, 0.1, 0.3, D == 2 ? 0.5 : 0.3, periodic, rng, x, r, L);
                        alert = 0.01;
                        skin = 0.02;
                        what = "dense poly RSA";
                        break;
                    case 2:  // loose monodisperse RSA, large alert (power cells need not touch)
                        rsa<D>(n, 0.1, 0.1, 0.1, periodic, rng, x, r, L);
                        alert = 0.15;
                        skin = 0.05;
                        what = "loose mono RSA, large alert";
                        break;
                    case 3:  // loose polydisperse 1:3, large alert
                        rsa<D>(n, 0.05, 0.15, 0.08, periodic, rng, x, r, L);
                        alert = 0.2;
                        skin = 0.05;
                        what = "loose poly RSA, large alert";
                        break;
                    case 4:  // overlapping random centres, polydisperse 1:3 (arbitrary input)
                        L = std::pow(static_cast<double>(n), 1.0 / D) * 0.5;
                        uniform<D>(n, L, 0.05, 0.15, rng, x, r);
                        alert = 0.1;
                        skin = 0.03;
                        what = "overlapping uniform poly";
                        break;
                }
                SCOPED_TRACE(what + " n=" + std::to_string(x.size()) + " mask=" + std::to_string(mask));
                // the periodic no-overlap RSA is periodic in all axes; fine for any mask
                auto box = makeBox<D>(mask, L);
                // give some grains positions outside the box (unwrapped) on periodic axes
                if (periodic)
                    for (std::size_t i = 0; i < x.size(); i += 7)
                        for (int k = 0; k < D; ++k)
                            if (box.periodic[k]) x[i][k] += ((i / 7) % 3 == 0 ? -1.0 : 2.0) * L;
                auto ref = bruteForcePairs<D>(x.data(), r.data(), static_cast<int>(x.size()), alert, box);
                refPairs += static_cast<long long>(ref.size());
                indirect += checkConfig<D>(x, r, box, alert, skin, useBrute, rng).nIndirectPairs;
            }
    // the reference must find pairs, otherwise the test is vacuous
    EXPECT_GT(refPairs, 10);
    // the sweep must exercise pairs that are not triangulation edges (the completing walk)
    EXPECT_GT(indirect, 0);
    std::printf("[ info     ] %dD sizes up to %d: %lld reference pairs, %lld candidate pairs not triangulation edges\n",
                D, sizes.back(), refPairs, indirect);
}

template<int D>
void largeSweep(int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    for (int kind = 0; kind < 2; ++kind) {
        std::vector<Vec<D>> x;
        std::vector<double> r;
        double L;
        unsigned mask;
        double alert, skin;
        if (kind == 0) {
            lattice<D>(n, 0.44, 0.48, 0.02, rng, x, r, L);  // dense, near-monodisperse lattice
            mask = 1u;
            alert = 0.08;
            skin = 0.03;
        } else {
            rsa<D>(n, 0.1, 0.3, D == 2 ? 0.45 : 0.28, true, rng, x, r, L);  // polydisperse 1:3
            mask = D == 2 ? 3u : 7u;
            alert = 0.05;
            skin = 0.02;
        }
        SCOPED_TRACE("large kind=" + std::to_string(kind) + " n=" + std::to_string(x.size()));
        auto box = makeBox<D>(mask, L);
        NeighbourSearch<D> ns(skin);
        ns.setPeriodicBox(box);
        ASSERT_TRUE(ns.update(x.data(), r.data(), static_cast<int>(x.size()), alert));
        auto ref = cellListPairs<D>(x.data(), r.data(), static_cast<int>(x.size()), alert, box);
        EXPECT_GT(ref.size(), x.size() / 4);
        EXPECT_TRUE(containsAll<D>(ns.candidates(), ref));
        EXPECT_TRUE(wellFormed<D>(ns.candidates(), x.data(), r.data(), static_cast<int>(x.size()), box,
                                  alert + skin + 1e-9 * L));
        auto refWide = cellListPairs<D>(x.data(), r.data(), static_cast<int>(x.size()), alert + skin, box);
        EXPECT_TRUE(sameSet<D>(ns.candidates(), refWide));
    }
}

// ------------------------------------------------------------------------------------
// references and the checker itself
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchReference, BruteForceHandComputed) {
    // three grains on a line, one periodic axis of length 10
    std::vector<Vec<2>> x{Vec<2>(0.5, 0.0), Vec<2>(2.0, 0.0), Vec<2>(9.7, 0.0)};
    std::vector<double> r{0.5, 0.5, 0.5};
    auto box = makeBox<2>(1u, 10.0);
    box.hi[1] = 1.0;
    // gaps: (0,1) 0.5; (0,2) direct 8.2, via image -1 of 2: x=-0.3 -> dist 0.8, gap -0.2; (1,2) 6.7 / 2.3-1=1.3
    auto p = bruteForcePairs<2>(x.data(), r.data(), 3, 0.6, box);
    std::vector<CandidatePair<2>> expect{{0, 1, {0, 0}}, {0, 2, {-1, 0}}};
    EXPECT_TRUE(sameSet<2>(p, expect));
    // n = 1, grain touching its own images in a small periodic box: only the lex-positive image
    std::vector<Vec<2>> y{Vec<2>(0.2, 0.3)};
    std::vector<double> ry{0.3};
    auto small = makeBox<2>(3u, 1.0);
    auto q = bruteForcePairs<2>(y.data(), ry.data(), 1, 0.5, small);  // gap to image (1,0),(0,1): 0.4; (1,1): 0.814
    std::vector<CandidatePair<2>> expectSelf{{0, 0, {1, 0}}, {0, 0, {0, 1}}};
    EXPECT_TRUE(sameSet<2>(q, expectSelf));
    auto q2 = bruteForcePairs<2>(y.data(), ry.data(), 1, 0.9, small);
    EXPECT_EQ(q2.size(), 4u);  // (1,0), (0,1), (1,1), (1,-1)
}

TEST(NeighbourSearchReference, CheckerDetectsDefects) {
    std::mt19937_64 rng(7);
    std::vector<Vec<3>> x;
    std::vector<double> r;
    double L;
    rsa<3>(300, 0.1, 0.3, 0.3, false, rng, x, r, L);
    auto box = makeBox<3>(0u, L);
    const int n = static_cast<int>(x.size());
    auto ref = bruteForcePairs<3>(x.data(), r.data(), n, 0.05, box);
    ASSERT_GT(ref.size(), 10u);
    auto c = ref;
    c.erase(c.begin() + 3);
    EXPECT_FALSE(containsAll<3>(c, ref));
    auto d = ref;
    d.push_back(ref[2]);
    EXPECT_FALSE(wellFormed<3>(d, x.data(), r.data(), n, box, 1.0));
    auto e = ref;
    e.push_back(CandidatePair<3>{ref[2].j, ref[2].i, {0, 0, 0}});  // mirrored duplicate / wrong order
    EXPECT_FALSE(wellFormed<3>(e, x.data(), r.data(), n, box, 1.0));
    EXPECT_TRUE(wellFormed<3>(ref, x.data(), r.data(), n, box, 0.05 + 1e-12));
    EXPECT_FALSE(wellFormed<3>(ref, x.data(), r.data(), n, box, 0.0));  // some gaps are positive
}

template<int D>
void cellListVsBrute(unsigned seed) {
    std::mt19937_64 rng(seed);
    for (unsigned mask : masks<D>())
        for (int n : {1, 2, 50, 800}) {
            std::vector<Vec<D>> x;
            std::vector<double> r;
            const double L = std::pow(static_cast<double>(n), 1.0 / D) * 0.6;
            uniform<D>(n, L, 0.05, 0.15, rng, x, r);
            auto box = makeBox<D>(mask, std::max(L, 0.4));
            for (double alert : {0.0, 0.05, 0.4}) {
                SCOPED_TRACE("n=" + std::to_string(n) + " mask=" + std::to_string(mask));
                auto a = bruteForcePairs<D>(x.data(), r.data(), n, alert, box);
                auto b = cellListPairs<D>(x.data(), r.data(), n, alert, box);
                EXPECT_TRUE(sameSet<D>(a, b));
                EXPECT_TRUE(wellFormed<D>(b, x.data(), r.data(), n, box, alert + 1e-12));
            }
        }
}

TEST(NeighbourSearchReference, CellListMatchesBruteForce2D) { cellListVsBrute<2>(11); }
TEST(NeighbourSearchReference, CellListMatchesBruteForce3D) { cellListVsBrute<3>(12); }

// ------------------------------------------------------------------------------------
// property tests against brute force (10 .. 2000 grains)
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchProperty, Random2DSmall) { propertySweep<2>({10, 100}, true, 21); }
TEST(NeighbourSearchProperty, Random3DSmall) { propertySweep<3>({10, 100}, true, 22); }
TEST(NeighbourSearchProperty, Random2DMedium) { propertySweep<2>({1500}, true, 23); }
TEST(NeighbourSearchProperty, Random3DMedium) { propertySweep<3>({1500}, true, 24); }
TEST(NeighbourSearchProperty, Random2DManySeeds) {
    for (unsigned s = 100; s < 110; ++s) propertySweep<2>({30, 300}, true, s);
}
TEST(NeighbourSearchProperty, Random3DManySeeds) {
    for (unsigned s = 200; s < 206; ++s) propertySweep<3>({30, 300}, true, s);
}

// large sets against the cell-list reference (itself verified against brute force above)
TEST(NeighbourSearchProperty, Large2D) {
    largeSweep<2>(10000, 31);
    largeSweep<2>(100000, 32);
}
TEST(NeighbourSearchProperty, Large3D) {
    largeSweep<3>(10000, 33);
    largeSweep<3>(100000, 34);
}

// ------------------------------------------------------------------------------------
// configurations where triangulation edges alone are not enough
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchHard, PairHiddenBehindThirdGrain) {
    // 2D: grains 0 and 2 are within alert of each other but grain 1 between them separates
    // their power cells (no edge 0-2 in the regular triangulation).
    {
        std::vector<Vec<2>> x{Vec<2>(-1, 0), Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 5)};
        std::vector<double> r{0.1, 0.1, 0.1, 0.1};
        PeriodicBox<2> box;
        NeighbourSearch<2> ns(0.01);
        ns.update(x.data(), r.data(), 4, 1.85);
        auto ref = bruteForcePairs<2>(x.data(), r.data(), 4, 1.85, box);
        ASSERT_TRUE(std::any_of(ref.begin(), ref.end(), [](auto& c) { return c.i == 0 && c.j == 2; }));
        EXPECT_TRUE(containsAll<2>(ns.candidates(), ref));
        EXPECT_GE(ns.stats().nIndirectPairs, 1);  // (0, 2) is not an edge of the triangulation
    }
    // 3D: a large grain surrounded by small ones, small ones within alert across it, and a
    // small grain inside a big one (not in its own power cell)
    {
        std::vector<Vec<3>> x{Vec<3>(0, 0, 0), Vec<3>(1.05, 0, 0), Vec<3>(-1.05, 0, 0), Vec<3>(0, 1.05, 0),
                              Vec<3>(0, -1.05, 0), Vec<3>(0, 0, 1.05), Vec<3>(0.3, 0.2, 0.1), Vec<3>(0, 0, -1.05)};
        std::vector<double> r{1.0, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05};
        PeriodicBox<3> box;
        long long indirect = 0, notOwn = 0;
        for (double alert : {0.0, 0.5, 1.5, 2.5}) {
            NeighbourSearch<3> ns(0.01);
            ns.update(x.data(), r.data(), 8, alert);
            indirect += ns.stats().nIndirectPairs;
            notOwn += ns.stats().nNotOwnCell;
            auto ref = bruteForcePairs<3>(x.data(), r.data(), 8, alert, box);
            EXPECT_TRUE(containsAll<3>(ns.candidates(), ref)) << "alert " << alert;
            EXPECT_TRUE(wellFormed<3>(ns.candidates(), x.data(), r.data(), 8, box, alert + 0.01 + 1e-9));
        }
        EXPECT_GT(indirect, 0);
        EXPECT_GT(notOwn, 0);  // grain 6 sits inside grain 0: hidden or outside its own cell
    }
}

template<int D>
void adversarialLargeAlert(unsigned seed) {
    // radius ratio 1:10, alert up to 3 * rmax, random (overlapping) centres
    std::mt19937_64 rng(seed);
    long long indirect = 0, hidden = 0;
    for (int rep = 0; rep < 6; ++rep)
        for (double alert : {0.0, 0.1, 0.6, 1.5}) {
            std::vector<Vec<D>> x;
            std::vector<double> r;
            const int n = 400;
            const double L = std::pow(static_cast<double>(n), 1.0 / D) * (rep % 2 ? 0.4 : 1.5);
            uniform<D>(n, L, 0.05, 0.5, rng, x, r);
            auto box = makeBox<D>(rep % 3 == 2 ? 1u : 0u, L);
            SCOPED_TRACE("rep=" + std::to_string(rep) + " alert=" + std::to_string(alert));
            const auto st = checkConfig<D>(x, r, box, alert, 0.02, true, rng, false);
            indirect += st.nIndirectPairs;
            hidden += st.nNotOwnCell;
        }
    EXPECT_GT(indirect, 0);
    EXPECT_GT(hidden, 0);
    std::printf("[ info     ] %dD: %lld candidate pairs not triangulation edges, %lld points hidden/outside own cell\n",
                D, indirect, hidden);
}
TEST(NeighbourSearchHard, LargeAlertRatio10_2D) { adversarialLargeAlert<2>(41); }
TEST(NeighbourSearchHard, LargeAlertRatio10_3D) { adversarialLargeAlert<3>(42); }

// ------------------------------------------------------------------------------------
// degenerate inputs
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchDegenerate, EmptyAndSingle) {
    NeighbourSearch<3> ns(0.1);
    EXPECT_TRUE(ns.update(nullptr, nullptr, 0, 0.0));
    EXPECT_TRUE(ns.candidates().empty());
    EXPECT_FALSE(ns.update(nullptr, nullptr, 0, 0.0));
    std::vector<Vec<3>> x{Vec<3>(0.5, 0.5, 0.5)};
    std::vector<double> r{0.2};
    EXPECT_TRUE(ns.update(x.data(), r.data(), 1, 0.0));
    EXPECT_TRUE(ns.candidates().empty());
    // single grain in a small periodic box touches its own images
    auto box = makeBox<3>(3u, 1.0);  // x and y periodic, L = 1
    ns.setPeriodicBox(box);
    EXPECT_TRUE(ns.update(x.data(), r.data(), 1, 0.65));
    auto ref = bruteForcePairs<3>(x.data(), r.data(), 1, 0.65, box);
    ASSERT_EQ(ref.size(), 2u);  // (1,0,0) and (0,1,0); diagonal gap 1.014 > 0.65
    EXPECT_TRUE(containsAll<3>(ns.candidates(), ref));
    EXPECT_TRUE(wellFormed<3>(ns.candidates(), x.data(), r.data(), 1, box, 0.65 + 0.1 + 1e-9));
    // period much smaller than the cutoff: many images
    EXPECT_TRUE(ns.update(x.data(), r.data(), 1, 3.0));
    auto ref2 = bruteForcePairs<3>(x.data(), r.data(), 1, 3.0, box);
    EXPECT_GT(ref2.size(), 10u);
    EXPECT_TRUE(containsAll<3>(ns.candidates(), ref2));
    EXPECT_TRUE(wellFormed<3>(ns.candidates(), x.data(), r.data(), 1, box, 3.1 + 1e-9));
}

template<int D>
int degenerateSet(const std::vector<Vec<D>>& x, const std::vector<double>& r, const PeriodicBox<D>& box,
                  const std::string& what) {
    SCOPED_TRACE(what);
    const int n = static_cast<int>(x.size());
    int hidden = 0;
    for (double alert : {0.0, 0.05, 0.5}) {
        NeighbourSearch<D> ns(0.02);
        ns.setPeriodicBox(box);
        EXPECT_NO_THROW(ns.update(x.data(), r.data(), n, alert));
        hidden += ns.stats().nHidden;
        auto ref = bruteForcePairs<D>(x.data(), r.data(), n, alert, box);
        EXPECT_TRUE(containsAll<D>(ns.candidates(), ref)) << "alert " << alert;
        EXPECT_TRUE(wellFormed<D>(ns.candidates(), x.data(), r.data(), n, box, alert + 0.02 + 1e-9));
    }
    return hidden;
}

TEST(NeighbourSearchDegenerate, CollinearAndCoplanar) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<Vec<2>> x2;
    std::vector<Vec<3>> x3, p3;
    std::vector<double> r;
    for (int i = 0; i < 200; ++i) {
        const double s = 40.0 * U(rng);
        x2.push_back(Vec<2>(s, 0.5 * s));
        x3.push_back(Vec<3>(s, -0.3 * s, 0.2 * s));
        p3.push_back(Vec<3>(40.0 * U(rng), 40.0 * U(rng), 0.0));
        r.push_back(0.05 + 0.1 * U(rng));
    }
    degenerateSet<2>(x2, r, PeriodicBox<2>{}, "collinear 2D");
    degenerateSet<3>(x3, r, PeriodicBox<3>{}, "collinear 3D");
    degenerateSet<3>(p3, r, PeriodicBox<3>{}, "coplanar 3D");
    degenerateSet<3>(p3, r, makeBox<3>(3u, 40.0), "coplanar 3D periodic in the plane");
    // lattice points (many cospherical quadruples) in a plane and in 3D
    std::vector<Vec<3>> g;
    std::vector<double> rg;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 0; k < 6; ++k) {
                g.push_back(Vec<3>(i, j, k));
                rg.push_back(0.45);
            }
    degenerateSet<3>(g, rg, PeriodicBox<3>{}, "exact cubic lattice");
    degenerateSet<3>(g, rg, makeBox<3>(7u, 6.0), "exact cubic lattice, fully periodic");
    std::vector<Vec<2>> g2;
    std::vector<double> rg2;
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) {
            g2.push_back(Vec<2>(i, j));
            rg2.push_back(i % 2 ? 0.45 : 0.2);
        }
    degenerateSet<2>(g2, rg2, makeBox<2>(1u, 15.0), "exact square lattice");
}

TEST(NeighbourSearchDegenerate, DuplicatesAndHiddenPoints) {
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    // identical positions and radii (identical weighted points), different radii at the same
    // position (the smaller one is hidden), a small grain inside a big one
    std::vector<Vec<3>> x;
    std::vector<double> r;
    for (int i = 0; i < 100; ++i) {
        Vec<3> p(4.0 * U(rng), 4.0 * U(rng), 4.0 * U(rng));
        x.push_back(p);
        r.push_back(0.2);
        if (i % 3 == 0) {
            x.push_back(p);
            r.push_back(0.2);
        }
        if (i % 5 == 0) {
            x.push_back(p);
            r.push_back(0.05);
        }
        if (i % 7 == 0) {
            x.push_back(p + Vec<3>(0.02, 0.0, 0.0));
            r.push_back(0.01);
        }
    }
    EXPECT_GT(degenerateSet<3>(x, r, PeriodicBox<3>{}, "3D duplicates"), 0);
    EXPECT_GT(degenerateSet<3>(x, r, makeBox<3>(7u, 4.0), "3D duplicates periodic"), 0);
    std::vector<Vec<2>> y;
    std::vector<double> ry;
    for (std::size_t i = 0; i < x.size(); ++i) {
        y.push_back(Vec<2>(x[i][0], x[i][1]));
        ry.push_back(r[i]);
    }
    EXPECT_GT(degenerateSet<2>(y, ry, PeriodicBox<2>{}, "2D duplicates"), 0);
    EXPECT_GT(degenerateSet<2>(y, ry, makeBox<2>(2u, 4.0), "2D duplicates periodic y"), 0);
    // all grains at one point
    std::vector<Vec<3>> same(30, Vec<3>(1.0, 2.0, 3.0));
    std::vector<double> rs(30, 0.1);
    for (int i = 0; i < 30; i += 4) rs[i] = 0.3;
    EXPECT_GT(degenerateSet<3>(same, rs, PeriodicBox<3>{}, "all at one point 3D"), 0);
    std::vector<Vec<2>> same2(30, Vec<2>(1.0, 2.0));
    EXPECT_GT(degenerateSet<2>(same2, rs, PeriodicBox<2>{}, "all at one point 2D"), 0);
    // a grain and its exact periodic image position (x and x + L)
    std::vector<Vec<2>> z{Vec<2>(0.5, 0.5), Vec<2>(3.5, 0.5), Vec<2>(1.5, 0.5)};
    std::vector<double> rz{0.4, 0.4, 0.4};
    degenerateSet<2>(z, rz, makeBox<2>(1u, 3.0), "grain on its own image");
    // zero radii
    std::vector<double> r0(y.size(), 0.0);
    degenerateSet<2>(y, r0, PeriodicBox<2>{}, "zero radii");
    // hidden points in lower-dimensional triangulations: duplicates on a plane / a line in 3D,
    // on a line in 2D, and two identical grains only (dimension 0)
    std::vector<Vec<3>> plane, line;
    std::vector<Vec<2>> line2;
    std::vector<double> rp;
    for (int i = 0; i < 80; ++i) {
        const double a = 5.0 * U(rng), b = 5.0 * U(rng);
        const double rr = 0.1 + 0.1 * U(rng);
        for (int c = 0; c < (i % 3 == 0 ? 3 : 1); ++c) {
            plane.push_back(Vec<3>(a, b, 0.0));
            line.push_back(Vec<3>(a, 2.0 * a, -a));
            line2.push_back(Vec<2>(a, -0.5 * a));
            rp.push_back(c == 2 ? 0.5 * rr : rr);
        }
    }
    EXPECT_GT(degenerateSet<3>(plane, rp, PeriodicBox<3>{}, "coplanar 3D with duplicates"), 0);
    EXPECT_GT(degenerateSet<3>(line, rp, PeriodicBox<3>{}, "collinear 3D with duplicates"), 0);
    EXPECT_GT(degenerateSet<2>(line2, rp, PeriodicBox<2>{}, "collinear 2D with duplicates"), 0);
    std::vector<Vec<3>> two(2, Vec<3>(0.1, 0.2, 0.3));
    std::vector<double> r2{0.2, 0.2};
    EXPECT_GT(degenerateSet<3>(two, r2, PeriodicBox<3>{}, "two identical grains"), 0);
    std::vector<Vec<2>> two2(2, Vec<2>(0.1, 0.2));
    EXPECT_GT(degenerateSet<2>(two2, r2, PeriodicBox<2>{}, "two identical grains 2D"), 0);
}

// ------------------------------------------------------------------------------------
// Verlet cache logic
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchVerlet, RebuildTriggers) {
    std::mt19937_64 rng(8);
    std::vector<Vec<3>> x;
    std::vector<double> r;
    double L;
    rsa<3>(500, 0.1, 0.3, 0.3, true, rng, x, r, L);
    const int n = static_cast<int>(x.size());
    const double skin = 0.04, alert = 0.01;
    NeighbourSearch<3> ns(skin);
    EXPECT_DOUBLE_EQ(ns.skin(), skin);
    EXPECT_TRUE(ns.update(x.data(), r.data(), n, alert));
    EXPECT_FALSE(ns.update(x.data(), r.data(), n, alert));  // nothing moved
    EXPECT_EQ(ns.nRebuilds(), 1);
    // One grain moving alone by s is s/2 from the centre of the displacements (the
    // others stay at 0): exactly skin along an axis is not "more than skin/2" from it.
    auto y = x;
    y[3][1] += skin * (1.0 - 1e-12);
    EXPECT_FALSE(ns.update(y.data(), r.data(), n, alert));
    y[3][1] = x[3][1] + skin * 1.001;
    EXPECT_TRUE(ns.update(y.data(), r.data(), n, alert));
    EXPECT_EQ(ns.nRebuilds(), 2);
    // displacement is measured from the last build, not the last call
    auto z = y;
    for (int s = 0; s < 8; ++s) {
        z[7][0] += 0.15 * skin;  // 0.15 ... 0.90 (no rebuild), 1.05 (rebuild)
        const bool rebuilt = ns.update(z.data(), r.data(), n, alert);
        EXPECT_EQ(rebuilt, s == 6) << "step " << s;
    }
    EXPECT_EQ(ns.nRebuilds(), 3);
    // two grains moving apart, each by 0.3 skin: the centre stays at 0, no rebuild;
    // each by 0.51 skin: the pair's gap may have changed by more than skin, rebuild
    auto u = z;
    u[1][2] += 0.3 * skin;
    u[2][2] -= 0.3 * skin;
    EXPECT_FALSE(ns.update(u.data(), r.data(), n, alert));
    u[1][2] = z[1][2] + 0.51 * skin;
    u[2][2] = z[2][2] - 0.51 * skin;
    EXPECT_TRUE(ns.update(u.data(), r.data(), n, alert));
    EXPECT_EQ(ns.nRebuilds(), 4);
    z = u;
    // radii change, alert change, n change, box change
    auto r2 = r;
    r2[0] *= 1.01;
    EXPECT_TRUE(ns.update(z.data(), r2.data(), n, alert));
    EXPECT_TRUE(ns.update(z.data(), r2.data(), n, 2 * alert));
    EXPECT_TRUE(ns.update(z.data(), r2.data(), n - 1, 2 * alert));
    EXPECT_FALSE(ns.update(z.data(), r2.data(), n - 1, 2 * alert));
    ns.setPeriodicBox(makeBox<3>(7u, L));
    EXPECT_TRUE(ns.update(z.data(), r2.data(), n - 1, 2 * alert));
    EXPECT_EQ(ns.nRebuilds(), 8);
    auto ref = bruteForcePairs<3>(z.data(), r2.data(), n - 1, 2 * alert, makeBox<3>(7u, L));
    EXPECT_TRUE(containsAll<3>(ns.candidates(), ref));
    // the user re-wraps a grain across the periodic face: positions jump by L -> rebuild, and
    // images refer to the positions as given
    auto w = z;
    w[5][0] += L;
    EXPECT_TRUE(ns.update(w.data(), r2.data(), n - 1, 2 * alert));
    auto refw = bruteForcePairs<3>(w.data(), r2.data(), n - 1, 2 * alert, makeBox<3>(7u, L));
    EXPECT_TRUE(containsAll<3>(ns.candidates(), refw));
}

TEST(NeighbourSearchVerlet, CloudMovingAsAWholeKeepsItsList) {
    // a periodic cloud translating by 20 skins (positions as given, not wrapped) with a
    // random relative motion: one build while the relative motion stays small, and the
    // cached set complete at every step
    std::mt19937_64 rng(10);
    std::normal_distribution<double> N01(0.0, 1.0);
    std::vector<Vec<3>> x;
    std::vector<double> r;
    double L;
    rsa<3>(600, 0.1, 0.3, 0.4, true, rng, x, r, L);
    const int n = static_cast<int>(x.size());
    const auto box = makeBox<3>(5u, L);  // periodic along x and z
    const double skin = 0.05, alert = 0.01;
    NeighbourSearch<3> ns(skin);
    ns.setPeriodicBox(box);
    const Vec<3> drift(0.3 * skin, -0.2 * skin, 0.4 * skin);  // 0.54 skin per step
    for (int step = 0; step < 40; ++step) {
        for (auto& p : x) p += drift + 1e-4 * skin * Vec<3>(N01(rng), N01(rng), N01(rng));
        ns.update(x.data(), r.data(), n, alert);
        const auto ref = bruteForcePairs<3>(x.data(), r.data(), n, alert, box);
        ASSERT_TRUE(containsAll<3>(ns.candidates(), ref)) << "step " << step;
    }
    EXPECT_EQ(ns.nRebuilds(), 1);  // the plain Verlet test would have rebuilt at every step
    // relative motion beyond the skin still rebuilds
    x[11] += Vec<3>(1.01 * skin, 0.0, 0.0);
    EXPECT_TRUE(ns.update(x.data(), r.data(), n, alert));
    EXPECT_TRUE(containsAll<3>(ns.candidates(), bruteForcePairs<3>(x.data(), r.data(), n, alert, box)));
}

TEST(NeighbourSearchVerlet, CacheStaysCompleteAlongATrajectory) {
    // random walk of all grains; at every step the (possibly cached) set must be complete
    std::mt19937_64 rng(9);
    std::normal_distribution<double> N01(0.0, 1.0);
    std::vector<Vec<2>> x;
    std::vector<double> r;
    double L;
    rsa<2>(800, 0.1, 0.3, 0.5, true, rng, x, r, L);
    const int n = static_cast<int>(x.size());
    auto box = makeBox<2>(3u, L);
    NeighbourSearch<2> ns(0.05);
    ns.setPeriodicBox(box);
    int rebuilt = 0;
    for (int step = 0; step < 60; ++step) {
        for (auto& p : x) p += 0.004 * Vec<2>(N01(rng), N01(rng));
        rebuilt += ns.update(x.data(), r.data(), n, 0.01);
        auto ref = bruteForcePairs<2>(x.data(), r.data(), n, 0.01, box);
        ASSERT_TRUE(containsAll<2>(ns.candidates(), ref)) << "step " << step;
    }
    EXPECT_EQ(rebuilt, ns.nRebuilds());
    EXPECT_GT(rebuilt, 1);   // moves accumulate beyond skin/2
    EXPECT_LT(rebuilt, 40);  // but the cache is reused
}

// ------------------------------------------------------------------------------------
// invalid arguments
// ------------------------------------------------------------------------------------
TEST(NeighbourSearchArguments, Invalid) {
    EXPECT_THROW(NeighbourSearch<2>(0.0), std::invalid_argument);
    EXPECT_THROW(NeighbourSearch<2>(-1.0), std::invalid_argument);
    EXPECT_THROW(NeighbourSearch<3>(std::nan("")), std::invalid_argument);
    EXPECT_THROW(NeighbourSearch<3>(std::numeric_limits<double>::infinity()), std::invalid_argument);
    NeighbourSearch<2> ns(0.1);
    std::vector<Vec<2>> x{Vec<2>(0, 0), Vec<2>(1, 0)};
    std::vector<double> r{0.5, 0.5};
    EXPECT_THROW(ns.update(x.data(), r.data(), -1, 0.0), std::invalid_argument);
    EXPECT_THROW(ns.update(x.data(), r.data(), 2, -0.1), std::invalid_argument);
    std::vector<double> rb{0.5, -0.5};
    EXPECT_THROW(ns.update(x.data(), rb.data(), 2, 0.0), std::invalid_argument);
    std::vector<Vec<2>> xb{Vec<2>(0, 0), Vec<2>(std::nan(""), 0)};
    EXPECT_THROW(ns.update(xb.data(), r.data(), 2, 0.0), std::invalid_argument);
    PeriodicBox<2> bad;
    bad.periodic[0] = true;
    bad.lo[0] = 1.0;
    bad.hi[0] = 1.0;
    EXPECT_THROW(ns.setPeriodicBox(bad), std::invalid_argument);
    EXPECT_TRUE(ns.update(x.data(), r.data(), 2, 0.0));  // still usable
    ASSERT_EQ(ns.candidates().size(), 1u);
    // a period absurdly small for the cutoff: refused, and no stale set is served afterwards
    PeriodicBox<2> tiny;
    tiny.periodic = {true, true};
    tiny.hi = {1e-3, 1e-3};
    ns.setPeriodicBox(tiny);
    EXPECT_THROW(ns.update(x.data(), r.data(), 2, 0.0), std::invalid_argument);
    EXPECT_TRUE(ns.candidates().empty());
    ns.setPeriodicBox(PeriodicBox<2>{});
    EXPECT_TRUE(ns.update(x.data(), r.data(), 2, 0.0));
    ASSERT_EQ(ns.candidates().size(), 1u);
    EXPECT_EQ(ns.candidates()[0].i, 0);
    EXPECT_EQ(ns.candidates()[0].j, 1);
}

}  // namespace
