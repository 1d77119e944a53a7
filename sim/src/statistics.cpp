#include "fleetbed/sim/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fleetbed::sim {

Proportion wilson_interval(long count, long runs, double z) {
  if (count < 0 || runs < 0 || count > runs)
    throw std::invalid_argument("wilson_interval: need 0 <= count <= runs");
  Proportion out;
  out.count = count;
  out.runs = runs;
  if (runs == 0) return out;
  const double n = static_cast<double>(runs);
  const double p = count / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  out.rate = p;
  // The interval contains p exactly in theory; clamp the rounding at the ends (p = 0 or 1).
  out.lower = std::clamp(centre - half, 0.0, p);
  out.upper = std::clamp(centre + half, p, 1.0);
  return out;
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = (values.size() - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - lo) * (values[hi] - values[lo]);
}

Quantiles summarize_values(const std::vector<double>& values) {
  Quantiles q;
  if (values.empty()) return q;
  q.p50 = quantile(values, 0.5);
  q.p90 = quantile(values, 0.9);
  q.p99 = quantile(values, 0.99);
  q.max = *std::max_element(values.begin(), values.end());
  q.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  return q;
}

}  // namespace fleetbed::sim
