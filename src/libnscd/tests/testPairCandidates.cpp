// SPDX-License-Identifier: GPL-3.0-or-later
// The candidate list follows the alert distance down again once the grains slow
// down (with hysteresis), instead of keeping the width set by the fastest moment.
#include "../src/PairCandidates.hpp"

#include <gtest/gtest.h>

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
  ASSERT_EQ(search.candidates().size(), 1u);
  const int rebuildsFast = search.nRebuilds();

  // a slower request within the hysteresis band keeps the list (no rebuild)
  for (double alert : {1.0, 0.6, 0.31}) {
    search.update(x.data(), r.data(), 2, alert);
    EXPECT_EQ(search.nRebuilds(), rebuildsFast) << "alert " << alert;
    EXPECT_EQ(search.candidates().size(), 1u) << "alert " << alert;
  }
  // at rest: the request falls below a quarter of the alert in use, the list narrows
  search.update(x.data(), r.data(), 2, 0.1);
  EXPECT_EQ(search.nRebuilds(), rebuildsFast + 1);
  EXPECT_TRUE(search.candidates().empty());
  // and stays narrow without rebuilding while the request stays put
  for (int k = 0; k < 5; ++k) search.update(x.data(), r.data(), 2, 0.1);
  EXPECT_EQ(search.nRebuilds(), rebuildsFast + 1);
  EXPECT_TRUE(search.candidates().empty());
  // growing again still gives the superset at once
  search.update(x.data(), r.data(), 2, 1.0);
  EXPECT_EQ(search.candidates().size(), 1u);
}

}  // namespace

TEST(PairCandidates, AlertShrinksBackWithHysteresis2D) { checkAlertShrinks<2>(); }
TEST(PairCandidates, AlertShrinksBackWithHysteresis3D) { checkAlertShrinks<3>(); }
