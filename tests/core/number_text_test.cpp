// Numbers as text (engine/src/core/number_text.cpp): format_double() is printf's "%.17g",
// format_shortest() the shortest text that reads back exactly.
#include "fleetbed/core/number_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fleetbed {
namespace {

// format_double() is "%.17g" in the C locale (now by std::to_chars, which is specified as
// that printf): the same text as snprintf over random bit patterns of every magnitude, the
// edge values, infinities and NaNs of both signs; append_double() appends the same.
TEST(FormatDouble, IsPrintfsSeventeenSignificantDigits) {
  auto printf17 = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e21,
                                1e-7,
                                123456789012345678.0,
                                5e-324,
                                2.2250738585072014e-308,
                                1.7976931348623157e308,
                                1e16,
                                9007199254740993.0,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    values.push_back(v);
  }
  std::uniform_real_distribution<double> metres(-500.0, 500.0);
  for (int i = 0; i < 100000; ++i) values.push_back(metres(rng));
  std::string appended, expected;
  for (double v : values) {
    ASSERT_EQ(format_double(v), printf17(v)) << printf17(v);
    append_double(appended, v);
    appended += ';';
    expected += printf17(v) + ';';
  }
  EXPECT_EQ(appended, expected);
}

// format_shortest(): integers below 1e15 without exponent or point; every other value the
// fewest significant digits that read back as exactly that value (hand-picked cases, then a
// round trip over random values).
TEST(FormatShortest, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(format_shortest(100.0), "100");
  EXPECT_EQ(format_shortest(-3.0), "-3");
  EXPECT_EQ(format_shortest(0.1), "0.1");
  EXPECT_EQ(format_shortest(0.30000000000000004), "0.30000000000000004");
  EXPECT_EQ(format_shortest(1.5e-7), "1.5e-07");
  EXPECT_EQ(format_shortest(1e300), "1e+300");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> metres(-500.0, 500.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = metres(rng);
    const std::string text = format_shortest(v);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    // Its significant digits: the mantissa's digits without sign, point and leading zeros.
    std::string digits = text.substr(0, text.find('e'));
    digits.erase(
        std::remove_if(digits.begin(), digits.end(), [](char c) { return c == '-' || c == '.'; }),
        digits.end());
    digits.erase(0, digits.find_first_not_of('0'));
    const int n = static_cast<int>(digits.size());
    if (n > 1) {          // one significant digit fewer no longer reads back
      char shorter[320];  // %g of a double fits; the compiler cannot know that n <= 17
      std::snprintf(shorter, sizeof shorter, "%.*g", n - 1, v);
      ASSERT_NE(std::strtod(shorter, nullptr), v) << text << " against " << shorter;
    }
  }
}

}  // namespace
}  // namespace fleetbed
