// The CSV writer: shortest round-trip numbers, empty cells for NaN, quoting.
#include <cmath>
#include <cfloat>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/csv_writer.hpp>

namespace {

std::string number(double v) {
  std::string s;
  kinelab::io::append_number(s, v);
  return s;
}

TEST(CsvWriter, ShortestForms) {
  EXPECT_EQ(number(0.1), "0.1");
  EXPECT_EQ(number(1.0), "1");
  EXPECT_EQ(number(-2.5), "-2.5");
  EXPECT_EQ(number(1e-300), "1e-300");
  EXPECT_EQ(number(123456.789), "123456.789");
  EXPECT_EQ(number(-0.0), "-0");
  EXPECT_EQ(number(std::numeric_limits<double>::quiet_NaN()), "");
  std::string s;
  kinelab::io::append_number(s, std::int64_t{-42});
  EXPECT_EQ(s, "-42");
}

TEST(CsvWriter, EveryDoubleReadsBackBitForBit) {
  // Random bit patterns cover subnormals, huge and tiny exponents; 20000 values.
  std::mt19937_64 rng(12345);
  std::ostringstream text;
  kinelab::io::CsvWriter csv(text);
  csv.header({"v"});
  std::vector<double> values;
  while (values.size() < 20000) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    values.push_back(v);
    csv.cell(v);
    csv.end_row();
  }
  csv.finish();
  const auto table = kinelab::io::parse_csv(text.str(), "mem");
  ASSERT_EQ(table.rows, values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint64_t a, b;
    const double back = table.at(i, 0);
    std::memcpy(&a, &values[i], sizeof a);
    std::memcpy(&b, &back, sizeof b);
    ASSERT_EQ(a, b) << "row " << i << ": " << values[i];
  }
}

TEST(CsvWriter, RowsCellsAndQuoting) {
  std::ostringstream text;
  kinelab::io::CsvWriter csv(text, ',', 16);  // tiny buffer: exercises the flushes
  csv.header({"frame", "a,b", "say \"hi\"", " pad"});
  csv.cell(std::int64_t{1});
  csv.cell(std::numeric_limits<double>::quiet_NaN());
  csv.cell(0.5);
  csv.empty_cell();
  csv.end_row();
  csv.cell(std::string_view("x"));
  csv.cell(2.0);
  csv.cell(3.0);
  csv.cell(4.0);
  csv.end_row();
  csv.finish();
  EXPECT_EQ(text.str(), "frame,\"a,b\",\"say \"\"hi\"\"\",\" pad\"\n1,,0.5,\nx,2,3,4\n");
}

TEST(CsvWriter, FailingStreamThrows) {
  std::ostringstream text;
  text.setstate(std::ios::badbit);
  kinelab::io::CsvWriter csv(text);
  csv.cell(1.0);
  csv.end_row();
  EXPECT_THROW(csv.finish(), kinelab::Error);
}

}  // namespace

// append_fixed: digits after the point by integer arithmetic. Reference: printf's "%.*f"
// (correctly rounded), which may differ only where value * 10^d lies within one rounding
// step of a half (then either neighbour is within half a unit of the last digit).
TEST(CsvWriterFixed, MatchesPrintfWithinHalfAUnitOfTheLastDigit) {
  std::uint64_t x = 88172645463325252ull;
  int exact = 0, checked = 0;
  for (int i = 0; i < 20000; ++i) {
    x ^= x << 13; x ^= x >> 7; x ^= x << 17;
    const double v = (static_cast<double>(x % 2000000001ull) - 1e9) * 1e-8 * ((i % 7) + 1);  // -70..70
    const int d = i % 10;
    std::string mine;
    kinelab::io::append_fixed(mine, v, d);
    char ref[64];
    std::snprintf(ref, sizeof ref, "%.*f", d, v);
    ++checked;
    if (mine == ref) { ++exact; continue; }
    // A tie-breaking difference: both read back within half a unit (plus rounding) of v.
    // Half a unit of the last digit, plus the rounding of v and of v * 10^d (a few ulp of v).
    EXPECT_LE(std::abs(std::stod(mine) - v), 0.5 * std::pow(10.0, -d) + 8 * std::abs(v) * DBL_EPSILON)
        << mine << " vs " << ref;
  }
  // The test values have 8 decimals, so d = 6, 7 meet many exact ties; still most agree.
  EXPECT_GT(exact, checked * 9 / 10);
  std::string s;
  kinelab::io::append_fixed(s, 1.25, 6);
  s += ',';
  kinelab::io::append_fixed(s, -0.0004, 3);
  s += ',';
  kinelab::io::append_fixed(s, 0.0004, 3);
  s += ',';
  kinelab::io::append_fixed(s, 12.5, 0);
  s += ',';
  kinelab::io::append_fixed(s, std::nan(""), 3);
  s += ',';
  kinelab::io::append_fixed(s, 1e300, 6);  // beyond 2^53 units: the shortest form
  EXPECT_EQ(s, "1.250000,0.000,0.000,13,,1e+300");  // a value that rounds to zero has no sign
}
