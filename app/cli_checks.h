#pragma once
// Checks of numeric command-line values, with short messages. CLI11's own range checks let
// NaN through (every comparison with it is false), print DBL_MAX in full (309 digits) as
// the bound of PositiveNumber, and an unsigned option takes "-1" as 2^64 - 1.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fleetbed::app {

namespace detail {
inline std::string format_bound(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}
}  // namespace detail

/// A finite number in [lo, hi], or in (lo, hi] when `above_lo` (a positive quantity).
inline CLI::Validator number_between(double lo, double hi, bool above_lo = false) {
  const std::string range = (above_lo ? "above " : "from ") + detail::format_bound(lo) +
                            (above_lo ? " up to " : " to ") + detail::format_bound(hi);
  return CLI::Validator(
      [lo, hi, above_lo, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0;
        const bool low_ok = above_lo ? v > lo : v >= lo;
        if (parsed && std::isfinite(v) && low_ok && v <= hi) return {};
        return "must be a number " + range + ", got '" + text + "'";
      },
      "NUMBER " + range);
}

/// A whole number in [lo, hi] (digits only, an optional leading '-' when lo < 0).
inline CLI::Validator whole_number_between(long long lo, long long hi) {
  const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0 &&
                            text.find_first_of(".eE") == std::string::npos;
        if (parsed && v >= lo && v <= hi) return {};
        return "must be a whole number " + range + ", got '" + text + "'";
      },
      "INT " + range);
}

/// A seed: a whole number from 0 to 2^64 - 1.
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits) std::strtoull(text.c_str(), nullptr, 10);
        if (digits && errno == 0) return {};
        return "must be a whole number from 0 to 18446744073709551615, got '" + text + "'";
      },
      "SEED");
}

}  // namespace fleetbed::app
