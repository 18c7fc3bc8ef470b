// Rainflow counting (ASTM E1049-85 §5.4.4) and Goodman (MODEL.md §8).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "kneering/common/errors.hpp"
#include "kneering/design/fatigue.hpp"

namespace kneering {
namespace {

std::map<double, double> counts_by_range(const std::vector<RainflowCycle>& cycles) {
  std::map<double, double> m;
  for (const RainflowCycle& c : cycles) m[c.range] += c.count;
  return m;
}

// ASTM E1049-85 (reapproved 2017), §5.4.4 and its Fig. 6: the history
// A..I = -2, 1, -3, 5, -1, 3, -4, 4, -2 counts as ranges (units) 3: 0.5,
// 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 (the standard's table of Fig. 6(d)).
TEST(Rainflow, AstmE1049WorkedExample) {
  const std::vector<double> h{-2, 1, -3, 5, -1, 3, -4, 4, -2};
  const auto cycles = rainflow_count(h);
  const std::map<double, double> expected{{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(counts_by_range(cycles), expected);
  // The full cycle of range 4 is C..D of the standard: -1 -> 3 (indices 4, 5), mean 1.
  bool found = false;
  for (const RainflowCycle& c : cycles)
    if (c.count == 1.0 && c.range == 4) {
      found = true;
      EXPECT_EQ(c.mean, 1.0);
      EXPECT_EQ(c.start_index, 4);
      EXPECT_EQ(c.end_index, 5);
    }
  EXPECT_TRUE(found);
}

TEST(Rainflow, ReversalsDropIntermediatePointsAndPlateaus) {
  // The example with points inserted on its slopes and a plateau: same counts.
  const std::vector<double> h{-2, 0, 1, 1, -3, 0, 5, -1, 1, 3, -4, 0, 4, 4, -2};
  const std::vector<double> plain{-2, 1, -3, 5, -1, 3, -4, 4, -2};
  EXPECT_EQ(counts_by_range(rainflow_count(h)), counts_by_range(rainflow_count(plain)));
  EXPECT_EQ(reversal_indices(h).size(), 9u);
  const std::vector<double> rise{0, 1, 2, 3};
  EXPECT_EQ(reversal_indices(rise), (std::vector<int>{0, 3}));
}

// Invariants on random histories: 2 * sum(counts) = reversals - 1; every
// range is the difference of two reversals; each reversal is used by the cycles
// as it is by the standard (a full cycle closes two points, a half one opens one).
TEST(Rainflow, InvariantsOnRandomHistories) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> h(5 + trial % 50);
    for (double& v : h) v = n(rng);
    const auto rev = reversal_indices(h);
    const auto cycles = rainflow_count(h);
    double total = 0, largest = 0;
    for (const RainflowCycle& c : cycles) {
      EXPECT_TRUE(c.count == 1.0 || c.count == 0.5);
      const int a = static_cast<int>(c.start_index), b = static_cast<int>(c.end_index);
      EXPECT_DOUBLE_EQ(c.range, std::abs(h[b] - h[a]));
      EXPECT_DOUBLE_EQ(c.mean, 0.5 * (h[a] + h[b]));
      total += c.count;
      largest = std::max(largest, c.range);
    }
    EXPECT_DOUBLE_EQ(2 * total, static_cast<double>(rev.size()) - 1) << "trial " << trial;
    // The largest range of the history (max - min) is always counted (at least half).
    double lo = h[0], hi = h[0];
    for (double v : h) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_DOUBLE_EQ(largest, hi - lo);
  }
}

TEST(Rainflow, RepeatedBlockCountsFullCycles) {
  // 0 -> 10 -> 0 repeated k times: k - 1 full cycles plus two halves of range 10.
  std::vector<double> h{0};
  for (int k = 0; k < 5; ++k) {  // push_back: GCC 12 warns falsely (-Wstringop-overflow) on insert
    h.push_back(10);
    h.push_back(0);
  }
  const auto m = counts_by_range(rainflow_count(h));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m.at(10), 5.0);
  EXPECT_TRUE(rainflow_count(std::vector<double>{3, 3, 3}).empty());
  EXPECT_TRUE(rainflow_count(std::vector<double>{}).empty());
}

TEST(Goodman, ClosedForms) {
  // Fully reversed: n = sigma_e / sigma_a. Pure static mean: n = sigma_u / sigma_m.
  EXPECT_DOUBLE_EQ(goodman_safety_factor(100, 0, 400, 1000), 4.0);
  EXPECT_DOUBLE_EQ(goodman_safety_factor(0, 250, 400, 1000), 4.0);
  // On the Goodman line: sigma_a / sigma_e + sigma_m / sigma_u = 1 -> n = 1.
  EXPECT_NEAR(goodman_safety_factor(200, 500, 400, 1000), 1.0, 1e-15);
  // Compressive mean is taken as zero.
  EXPECT_DOUBLE_EQ(goodman_safety_factor(100, -300, 400, 1000), 4.0);
  EXPECT_TRUE(std::isinf(goodman_safety_factor(0, 0, 400, 1000)));
  EXPECT_THROW(goodman_safety_factor(-1, 0, 400, 1000), InvalidInput);
  EXPECT_THROW(goodman_safety_factor(1, 0, 0, 1000), InvalidInput);
  EXPECT_THROW(goodman_safety_factor(1, std::nan(""), 400, 1000), InvalidInput);
}

TEST(Fatigue, ZeroToMaxToZeroIsOneCycleOfHalfTheRange) {
  Material m;  // steel
  const std::vector<double> h{0, 100e6, 300e6, 500e6, 300e6, 0};
  const FatigueSummary s = fatigue_summary(h, m);
  ASSERT_EQ(s.cycles.size(), 2u);  // two halves of range 500 MPa
  const double expected = 1.0 / (250e6 / m.endurance + 250e6 / m.ultimate);
  EXPECT_NEAR(s.safety_factor, expected, 1e-12 * expected);
  EXPECT_EQ(s.worst.range, 500e6);
  EXPECT_EQ(s.worst.mean, 250e6);
  // The worst cycle is the one with the smallest n_f. With sigma_e <= sigma_u
  // and means >= 0 that is the half cycle min -> max (a/sigma_e + (max - a)/sigma_u
  // grows with a), even when a smaller cycle sits at a higher mean.
  Material soft = m;
  soft.endurance = 100e6;
  soft.ultimate = 200e6;
  soft.yield = 150e6;
  const std::vector<double> two{-50e6, 50e6, -50e6, -50e6, 0, 110e6, 190e6, 110e6, 190e6};
  const FatigueSummary t = fatigue_summary(two, soft);
  double smallest = std::numeric_limits<double>::infinity();
  for (const RainflowCycle& c : t.cycles)
    smallest = std::min(smallest, goodman_safety_factor(c.range / 2, c.mean, soft.endurance, soft.ultimate));
  EXPECT_EQ(t.safety_factor, smallest);
  EXPECT_EQ(t.worst.range, 240e6);
  EXPECT_EQ(t.worst.count, 0.5);
  EXPECT_NEAR(t.safety_factor, 1.0 / (120.0 / 100 + 70.0 / 200), 1e-12);
  EXPECT_THROW(fatigue_summary(std::vector<double>{0, std::numeric_limits<double>::infinity()}, m), InvalidInput);
}

}  // namespace
}  // namespace kneering
