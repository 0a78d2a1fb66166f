// kinelab/number_text.hpp: numbers as text without float noise.
#include <gtest/gtest.h>

#include <charconv>

#include <kinelab/number_text.hpp>

namespace {

double parse(const std::string& s) {
  double v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

TEST(NumberText, ShortestTextReadsBackExactly) {
  EXPECT_EQ(kinelab::number_text(100.0), "100");  // not "100.000000" (std::to_string)
  EXPECT_EQ(kinelab::number_text(0.1), "0.1");
  EXPECT_EQ(kinelab::number_text(-2.25), "-2.25");
  for (double v : {60000.0 / 1001.0, 1.0 / 3.0, 1e-300, 123456.789e10, 0.060000000000000005})
    EXPECT_EQ(parse(kinelab::number_text(v)), v) << kinelab::number_text(v);
}

TEST(NumberText, TimeTextDropsTheRoundingNoiseOfDerivedTimes) {
  // 0.01 + 5 / 100.0 and 0.09 + 1 / 100.0: the sums' last bits are rounding, not time.
  EXPECT_EQ(kinelab::time_text(0.01 + 5 / 100.0), "0.06");
  EXPECT_EQ(kinelab::time_text(0.09 + 1 / 100.0), "0.1");
  EXPECT_EQ(kinelab::time_text(0.0), "0");
  EXPECT_EQ(kinelab::time_text(-321 / 150.0), "-2.14");
  EXPECT_EQ(kinelab::time_text(1.0 / 30.0), "0.0333333333333333");  // 15 significant digits
  EXPECT_EQ(kinelab::time_text(3600.125), "3600.125");
}

TEST(NumberText, FixedTextHasTheDeclaredDecimals) {
  EXPECT_EQ(kinelab::fixed_text(1.25, 3), "1.250");
  EXPECT_EQ(kinelab::fixed_text(0.0004, 3), "0.000");
  EXPECT_EQ(kinelab::fixed_text(12.3456, 0), "12");
}

}  // namespace
