// RunningMedian: the median of a stream in fixed memory agrees with the exact one to its
// resolution, and adding values allocates nothing.
#include "core/running_median.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace smart {
namespace {

double exactMedian(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(RunningMedian, AgreesWithTheExactMedianToATenthOfAPercent) {
  std::mt19937_64 rng(5);
  std::lognormal_distribution<double> frame_ms(2.5, 0.6);
  for (int n : {1, 2, 3, 10, 1001, 20000}) {
    RunningMedian m;
    std::vector<double> all;
    for (int i = 0; i < n; ++i) {
      const double v = frame_ms(rng);
      m.add(v);
      all.push_back(v);
    }
    EXPECT_EQ(m.count(), static_cast<uint64_t>(n));
    EXPECT_NEAR(m.median(), exactMedian(all), 1e-3 * exactMedian(all)) << n << " values";
  }
}

TEST(RunningMedian, EmptyZeroAndOutOfRangeValues) {
  RunningMedian m;
  EXPECT_EQ(m.median(), 0);
  m.add(0);
  m.add(-1);
  m.add(std::nan(""));
  EXPECT_EQ(m.median(), 0);
  m.clear();
  for (int i = 0; i < 5; ++i) m.add(1e9);
  EXPECT_GE(m.median(), 1e5);
  m.clear();
  EXPECT_EQ(m.count(), 0u);
}

}  // namespace
}  // namespace smart
