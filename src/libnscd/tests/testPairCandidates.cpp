// SPDX-License-Identifier: GPL-3.0-or-later
// The candidate list follows the alert distance down again once the grains slow
// down (with hysteresis), instead of keeping the width set by the fastest moment;
// the packed cache gives back exactly the list the search built.
#include "../src/PackedPairs.hpp"
#include "../src/PairCandidates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

namespace {

template<int Dim> void checkAlertShrinks() {
  using Vec = nscd::VecT<Dim>;
  const double skin = 0.05;
  nscd::detail::PairCandidates<Dim> search(skin);
  // two unit grains 1.0 apart (gap 1.0): a candidate only while alert + skin >= 1.0
  std::vector<Vec> x{Vec::Zero(), Vec::Zero()};
  x[1][0] = 3.0;
  const std::vector<double> r{1.0, 1.0};

  search.update(x.data(), r.data(), 2, 1.2);  // fast phase
  ASSERT_EQ(search.size(), 1u);
  const int rebuildsFast = search.nRebuilds();

  // a slower request within the hysteresis band keeps the list (no rebuild)
  for (double alert : {1.0, 0.6, 0.31}) {
    search.update(x.data(), r.data(), 2, alert);
    EXPECT_EQ(search.nRebuilds(), rebuildsFast) << "alert " << alert;
    EXPECT_EQ(search.size(), 1u) << "alert " << alert;
  }
  // at rest: the request falls below a quarter of the alert in use, the list narrows
  search.update(x.data(), r.data(), 2, 0.1);
  EXPECT_EQ(search.nRebuilds(), rebuildsFast + 1);
  EXPECT_TRUE((search.size() == 0));
  // and stays narrow without rebuilding while the request stays put
  for (int k = 0; k < 5; ++k) search.update(x.data(), r.data(), 2, 0.1);
  EXPECT_EQ(search.nRebuilds(), rebuildsFast + 1);
  EXPECT_TRUE((search.size() == 0));
  // growing again still gives the superset at once
  search.update(x.data(), r.data(), 2, 1.0);
  EXPECT_EQ(search.size(), 1u);
}

template<int Dim> struct TestPair {
  int i, j;
  std::array<int, Dim> image;
  bool operator==(const TestPair& o) const { return i == o.i && j == o.j && image == o.image; }
};

template<int Dim> std::vector<TestPair<Dim>> unpack(const nscd::detail::PackedPairs<Dim>& packed) {
  std::vector<TestPair<Dim>> out;
  packed.template forEach<TestPair<Dim>>([&](const TestPair<Dim>& p) { out.push_back(p); });
  return out;
}

template<int Dim> void checkPackedRoundTrip() {
  std::mt19937 rng(7 + Dim);
  std::uniform_int_distribution<int> index(0, 1000000000), small(-3, 3), coin(0, 3);
  std::vector<TestPair<Dim>> pairs;
  // extremes, i == j with an image, decreasing i, then random
  pairs.push_back({0, 0, {}});
  pairs.push_back({2147483647, 2147483647, {}});
  TestPair<Dim> self{5, 5, {}};
  self.image[0] = 1;
  self.image[Dim - 1] = -512;
  pairs.push_back(self);
  pairs.push_back({3, 2000000000, {}});
  pairs.push_back({1, 1, {}});
  for (int k = 0; k < 5000; ++k) {
    TestPair<Dim> p{index(rng), 0, {}};
    p.j = p.i + (coin(rng) == 0 ? index(rng) / 4 : small(rng) + 3);
    if (coin(rng) == 0)
      for (int d = 0; d < Dim; ++d) p.image[d] = small(rng);
    pairs.push_back(p);
  }
  nscd::detail::PackedPairs<Dim> packed;
  EXPECT_TRUE(unpack(packed).empty());
  packed.assign(pairs);
  EXPECT_EQ(packed.size(), pairs.size());
  EXPECT_TRUE(unpack(packed) == pairs);
  // a sorted neighbour list without images packs into a few bytes per pair
  std::vector<TestPair<Dim>> local;
  for (int i = 0; i < 10000; ++i)
    for (int dj : {1, 2, 30, 900}) local.push_back({i, i + dj, {}});
  packed.assign(local);
  EXPECT_TRUE(unpack(packed) == local);
  EXPECT_LE(packed.bytes().size(), 3 * local.size());
  packed.clear();
  EXPECT_EQ(packed.size(), 0u);
}

// The packed cache decodes to the search's own list, element by element
// (periodic images included), and is kept while the search keeps its list.
template<int Dim> void checkSameListAsSearch() {
  using Vec = nscd::VecT<Dim>;
  std::mt19937 rng(11 + Dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3000;
  const double L = Dim == 3 ? 30.0 : 120.0;
  std::vector<Vec> x(n);
  std::vector<double> r(n);
  for (int k = 0; k < n; ++k) {
    for (int d = 0; d < Dim; ++d) x[k][d] = L * u(rng);
    r[k] = 0.4 + 0.2 * u(rng);
  }
  Vec lo = Vec::Zero(), hi = Vec::Constant(L);
  std::array<bool, Dim> periodic{};
  periodic[0] = true;
  const double skin = 0.2, alert = 0.1;
  nscd::detail::PairCandidates<Dim> search(skin);
  search.setPeriodic(periodic, lo, hi);
  ASSERT_TRUE(search.update(x.data(), r.data(), n, alert));
  nscd::NeighbourSearch<Dim> reference(skin);
  nscd::PeriodicBox<Dim> box;
  box.periodic = periodic;
  for (int d = 0; d < Dim; ++d) box.lo[d] = lo[d], box.hi[d] = hi[d];
  reference.setPeriodicBox(box);
  // (the first alert PairCandidates builds for is the request itself)
  ASSERT_TRUE(reference.update(x.data(), r.data(), n, alert));
  // same set (the order within a grain's pairs follows CGAL's insertion order,
  // which draws on CGAL's default random generator: it differs between two builds
  // in one process; PackedPairs keeps whatever order it is given, tested above)
  std::vector<nscd::CandidatePair<Dim>> decoded;
  search.forEach([&](const nscd::detail::GrainPair<Dim>& p) { decoded.push_back(p); });
  std::vector<nscd::CandidatePair<Dim>> expected = reference.candidates();
  auto less = [](const nscd::CandidatePair<Dim>& a, const nscd::CandidatePair<Dim>& b) {
    return std::tie(a.i, a.j, a.image) < std::tie(b.i, b.j, b.image);
  };
  std::sort(decoded.begin(), decoded.end(), less);
  std::sort(expected.begin(), expected.end(), less);
  ASSERT_EQ(decoded.size(), expected.size());
  int withImage = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(decoded[k].i, expected[k].i) << k;
    ASSERT_EQ(decoded[k].j, expected[k].j) << k;
    ASSERT_EQ(decoded[k].image, expected[k].image) << k;
    withImage += expected[k].image[0] != 0;
  }
  EXPECT_GT(withImage, 0);  // the periodic case was exercised
  // moves within skin/2: no rebuild, the same list
  for (auto& p : x) p[Dim - 1] += 0.2 * skin;
  EXPECT_FALSE(search.update(x.data(), r.data(), n, alert));
  EXPECT_EQ(search.size(), expected.size());
  // takeCandidates empties the search's list until it rebuilds
  const std::size_t count = expected.size();
  EXPECT_EQ(reference.takeCandidates().size(), count);
  EXPECT_TRUE(reference.candidates().empty());
  EXPECT_FALSE(reference.update(x.data(), r.data(), n, alert));
  x[0][Dim - 1] += 3.0 * skin;  // one grain far beyond skin/2 of any common shift
  EXPECT_TRUE(reference.update(x.data(), r.data(), n, alert));
  EXPECT_FALSE(reference.candidates().empty());
}

}  // namespace

TEST(PackedPairs, RoundTrip2D) { checkPackedRoundTrip<2>(); }
TEST(PackedPairs, RoundTrip3D) { checkPackedRoundTrip<3>(); }
TEST(PairCandidates, PackedCacheIsTheSearchsList2D) { checkSameListAsSearch<2>(); }
TEST(PairCandidates, PackedCacheIsTheSearchsList3D) { checkSameListAsSearch<3>(); }
TEST(PairCandidates, AlertShrinksBackWithHysteresis2D) { checkAlertShrinks<2>(); }
TEST(PairCandidates, AlertShrinksBackWithHysteresis3D) { checkAlertShrinks<3>(); }
