// append_fixed (and the row writers of points3d_csv, which use the same code) against a
// plain reference of its definition: std::round(value · 10^d), printed as an integer by
// std::to_string with the point put back in; the shortest form (std::to_chars) from 2^53
// units on; nothing for NaN. The text must be identical, character for character, for
// every value and every d = 0..15, so that files keep their bytes whatever the formatter.
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_writer.hpp>

namespace {

std::string reference_fixed(double value, int decimals) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  if (std::isnan(value)) return "";
  const double scaled = std::round(value * kPow10[decimals]);
  if (!(std::fabs(scaled) < 9007199254740992.0)) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
  }
  const auto units = static_cast<long long>(scaled);  // -0.0 gives 0: no sign
  std::string digits = std::to_string(units < 0 ? -units : units);
  const auto d = static_cast<std::size_t>(decimals);
  if (digits.size() <= d) digits.insert(0, d + 1 - digits.size(), '0');
  std::string text = units < 0 ? "-" : "";
  text += digits.substr(0, digits.size() - d);
  if (d > 0) text += "." + digits.substr(digits.size() - d);
  return text;
}

std::string fixed(double value, int decimals) {
  std::string s;
  kinelab::io::append_fixed(s, value, decimals);
  return s;
}

TEST(FixedPointText, EqualsTheReferenceOnRandomValuesOfEveryMagnitude) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-20, 17), decimals(0, 15), sign(0, 1);
  for (int i = 0; i < 300000; ++i) {
    const double v = (sign(rng) ? -1.0 : 1.0) * mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = decimals(rng);
    ASSERT_EQ(fixed(v, d), reference_fixed(v, d)) << v << " with " << d << " decimals";
  }
}

TEST(FixedPointText, EqualsTheReferenceOnTrajectoryLikeValues) {
  // Positions in metres with 9 decimals and residuals in px with 7, as export.csv writes
  // them: many values near the roundings' halves, integer parts of 1-4 digits, both signs.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> metres(-12.0, 12.0), pixels(0.0, 2000.0);
  for (int i = 0; i < 200000; ++i) {
    const double m = metres(rng), px = pixels(rng);
    ASSERT_EQ(fixed(m, 9), reference_fixed(m, 9)) << m;
    ASSERT_EQ(fixed(px, 7), reference_fixed(px, 7)) << px;
    // A value that is exactly halfway at 9 decimals (k + 0.5 units) and its neighbours.
    const double half = (std::floor(m * 1e4) + 0.5) / 1e9;
    for (double v : {half, std::nextafter(half, 1.0), std::nextafter(half, -1.0)})
      ASSERT_EQ(fixed(v, 9), reference_fixed(v, 9)) << v;
  }
}

TEST(FixedPointText, EdgeCases) {
  const double inf = std::numeric_limits<double>::infinity();
  const double below_half = 0.49999999999999994;  // the double just below 0.5: rounds to 0, not 1
  const double two53 = 9007199254740992.0;
  const struct {
    double value;
    int decimals;
    const char* text;
  } cases[] = {
      {0.0, 3, "0.000"},          {-0.0, 3, "0.000"},       {-0.0004, 3, "0.000"},  // rounds to zero: no sign
      {1e-300, 9, "0.000000000"}, {0.5, 0, "1"},           {-0.5, 0, "-1"},        // halves away from zero
      {2.5, 0, "3"},              {-2.5, 0, "-3"},         {0.125, 2, "0.13"},
      {-0.125, 2, "-0.13"},       {below_half, 0, "0"},    {-below_half, 0, "0"},
      {1.25, 6, "1.250000"},      {12.5, 0, "13"},         {9.9999999995, 9, "10.000000000"},
      {-9.9999999995, 9, "-10.000000000"},                 {0.999, 15, "0.999000000000000"},
      {two53 - 1.0, 0, "9007199254740991"},                {two53, 0, "9007199254740992"},  // shortest form
      {-(two53 - 1.0), 0, "-9007199254740991"},            {1234567.123456789, 9, "1234567.123456789"},
      {123456789012.5, 3, "123456789012.500"},             {1e300, 6, "1e+300"},
      {inf, 3, "inf"},            {-inf, 3, "-inf"},       {std::nan(""), 3, ""},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(fixed(c.value, c.decimals), c.text) << c.value << " with " << c.decimals;
    EXPECT_EQ(reference_fixed(c.value, c.decimals), c.text) << "the reference itself, " << c.value;
  }
  // Every power of ten and its neighbours, at every precision.
  for (int e = -16; e <= 16; ++e)
    for (int d = 0; d <= 15; ++d) {
      const double p = std::pow(10.0, e);
      for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), -p})
        ASSERT_EQ(fixed(v, d), reference_fixed(v, d)) << v << " with " << d;
    }
}

// The digits are made eight at a time from two 4-digit halves, each in its own part of a
// 64-bit word: every value of each half (with the other half fixed), in both 8-digit
// groups of a 16-digit number below 2^53 (the top half is then at most 9007), must print
// as std::to_string prints it.
TEST(FixedPointText, EveryFourDigitHalfInEveryPosition) {
  for (long long half = 0; half < 10000; ++half)
    for (long long v : {half * 10000 + 1234, 5678 * 10000 + half, (half * 10000 + 1234) * 100000000 + 87654321,
                        4321LL * 100000000 * 10000 + half * 100000000 + 12345678}) {
      if (v >= 9007199254740992LL) continue;
      ASSERT_EQ(fixed(static_cast<double>(v), 0), std::to_string(v));
      ASSERT_EQ(fixed(static_cast<double>(-v), 0), v == 0 ? "0" : "-" + std::to_string(v));
    }
}

TEST(FixedPointText, RefusesDecimalsOutOfRangeButNotForNaN) {
  EXPECT_THROW(fixed(1.0, 16), kinelab::Error);
  EXPECT_THROW(fixed(1.0, -1), kinelab::Error);
  EXPECT_EQ(fixed(std::nan(""), 16), "");  // an empty cell needs no precision
}

}  // namespace
