#pragma once
/// \file statistics.h
/// Honest statistics of a batch: proportions with their Wilson score interval, and
/// quantiles of measured times.

#include <vector>

namespace fleetbed::sim {

/// The normal quantile of a two-sided 95 % interval, Phi^-1(0.975).
constexpr double kZ95 = 1.959963984540054;

/// A proportion `count` of `runs` with its Wilson score interval [lower, upper].
struct Proportion {
  long count = 0;
  long runs = 0;
  double rate = 0.0;   ///< count / runs; 0 when runs is 0
  double lower = 0.0;  ///< Wilson lower bound; 0 when runs is 0
  double upper = 1.0;  ///< Wilson upper bound; 1 when runs is 0 (nothing is known)
};

/// Wilson score interval (Wilson 1927; Brown, Cai and DasGupta 2001, eq. 4) of `count`
/// successes in `runs` trials at normal quantile `z`:
///   centre = (p + z^2 / 2n) / (1 + z^2 / n),
///   half   = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / 4n^2).
/// Unlike the normal approximation it stays inside [0, 1] and is not degenerate at 0 or n.
/// Requires 0 <= count <= runs.
Proportion wilson_interval(long count, long runs, double z = kZ95);

/// The p-quantile (0 <= p <= 1) of `values` by linear interpolation between order
/// statistics (Hyndman and Fan type 7, as R's and NumPy's default): h = (n - 1) p,
/// x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). 0 for no values.
double quantile(std::vector<double> values, double p);

/// p50, p90, p99, max and mean of a set of values (all 0 for none).
struct Quantiles {
  double p50 = 0.0;
  double p90 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};

/// The quantiles of `values` (see quantile()).
Quantiles summarize_values(const std::vector<double>& values);

}  // namespace fleetbed::sim
