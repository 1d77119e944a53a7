#include "fleetbed/core/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fleetbed {

namespace {

// "%.17g" of `value` into buf (at least 32 chars); returns the end. std::to_chars with a
// precision is specified as printf in the C locale, and is several times faster (about 70
// against 370 ns a number here); infinities and NaNs keep printf's spelling.
char* write_double(char* buf, double value) {
  if (!std::isfinite(value)) return buf + std::snprintf(buf, 32, "%.17g", value);
  return std::to_chars(buf, buf + 32, value, std::chars_format::general, 17).ptr;
}

}  // namespace

std::string format_double(double value) {
  char buf[32];
  return std::string(buf, write_double(buf, value));
}

void append_double(std::string& out, double value) {
  char buf[32];
  out.append(buf, write_double(buf, value));
}

std::string format_shortest(double value) {
  char buf[40];
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

}  // namespace fleetbed
