// Tests of sim/src/statistics.cpp: Wilson intervals against hand-computed values, quantiles.
#include "fleetbed/sim/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fleetbed::sim {
namespace {

TEST(WilsonInterval, ZeroOfTenHasUpperBoundZSquaredOverNPlusZSquared) {
  // k = 0: the centre and half width coincide, upper = z^2 / (n + z^2) = 3.8415 / 13.8415.
  const Proportion p = wilson_interval(0, 10);
  EXPECT_EQ(p.rate, 0.0);
  EXPECT_EQ(p.lower, 0.0);
  EXPECT_NEAR(p.upper, kZ95 * kZ95 / (10.0 + kZ95 * kZ95), 1e-12);
  EXPECT_NEAR(p.upper, 0.2775327999, 1e-9);
}

TEST(WilsonInterval, HandComputedValues) {
  // Computed with the other common form, (k + z^2/2) / (n + z^2) +/- z sqrt(n) / (n + z^2)
  // sqrt(p q + z^2 / 4n), at z = 1.959963984540054.
  struct Case {
    long k, n;
    double lower, upper;
  };
  const Case cases[] = {{5, 10, 0.2365930905, 0.7634069095},
                        {10, 10, 0.7224672001, 1.0},
                        {81, 263, 0.2552885199, 0.3662095770},
                        {1, 50, 0.0035392593, 0.1049544359},
                        {48, 50, 0.8653990931, 0.9889611157}};
  for (const Case& c : cases) {
    const Proportion p = wilson_interval(c.k, c.n);
    EXPECT_NEAR(p.rate, static_cast<double>(c.k) / c.n, 1e-15);
    EXPECT_NEAR(p.lower, c.lower, 1e-9) << c.k << "/" << c.n;
    EXPECT_NEAR(p.upper, c.upper, 1e-9) << c.k << "/" << c.n;
  }
}

TEST(WilsonInterval, SymmetricAndNested) {
  // Swapping successes and failures mirrors the interval; more runs narrow it.
  const Proportion a = wilson_interval(3, 20), b = wilson_interval(17, 20);
  EXPECT_NEAR(a.lower, 1.0 - b.upper, 1e-12);
  EXPECT_NEAR(a.upper, 1.0 - b.lower, 1e-12);
  const Proportion more = wilson_interval(30, 200);
  EXPECT_LT(more.upper - more.lower, a.upper - a.lower);
}

TEST(WilsonInterval, NoRunsMeansNothingIsKnown) {
  const Proportion p = wilson_interval(0, 0);
  EXPECT_EQ(p.lower, 0.0);
  EXPECT_EQ(p.upper, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
}

TEST(Quantile, LinearInterpolationBetweenOrderStatistics) {
  const std::vector<double> v{5, 1, 4, 2, 3};  // sorted: 1 2 3 4 5
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 4.6);  // h = 3.6
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.99), 7.0);
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
  const Quantiles q = summarize_values(v);
  EXPECT_DOUBLE_EQ(q.p50, 3.0);
  EXPECT_DOUBLE_EQ(q.p99, 4.96);
  EXPECT_DOUBLE_EQ(q.max, 5.0);
  EXPECT_DOUBLE_EQ(q.mean, 3.0);
}

}  // namespace
}  // namespace fleetbed::sim
