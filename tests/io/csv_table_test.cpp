// The CSV reader: values, missing cells, and the file:line messages of malformed files.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <thread>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>

#include "support/test_support.hpp"

namespace {

using kinelab::io::CsvReadOptions;
using kinelab::io::parse_csv;

/// The DataError message parse_csv throws for `text`, or "" when it does not throw.
std::string error_of(const std::string& text, const CsvReadOptions& options = {}) {
  try {
    parse_csv(text, "f.csv", options);
  } catch (const kinelab::DataError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsHeaderAndNumbers) {
  const auto t = parse_csv("frame,a_x,a_y\n0,1.5,-2\n1,3e2,0.25\n", "f.csv");
  ASSERT_EQ(t.names(), (std::vector<std::string>{"frame", "a_x", "a_y"}));
  ASSERT_EQ(t.rows, 2u);
  ASSERT_EQ(t.columns, 3u);
  EXPECT_EQ(t.at(0, 0), 0.0);
  EXPECT_EQ(t.at(0, 1), 1.5);
  EXPECT_EQ(t.at(0, 2), -2.0);
  EXPECT_EQ(t.at(1, 1), 300.0);
  EXPECT_EQ(t.at(1, 2), 0.25);
  EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(t.where(1), "f.csv:3");
  EXPECT_EQ(t.column("a_y"), 2u);
  EXPECT_FALSE(t.column("b").has_value());
}

// The values live behind the table's pimpl: a copy owns its own, a move hands them over
// and leaves the source an empty table (no rows, no values), never one whose at() reads
// freed storage.
TEST(CsvTable, CopiesOwnTheirValuesAndMovesLeaveAnEmptyTable) {
  auto original = kinelab::io::parse_csv("a,b\n1,2\n3,4\n", "t.csv");
  const kinelab::io::CsvTable copy = original;
  ASSERT_EQ(copy.values().size(), 4u);
  EXPECT_NE(copy.values().data(), original.values().data());
  EXPECT_TRUE(std::ranges::equal(copy.values(), original.values()));
  const double* storage = original.values().data();
  const kinelab::io::CsvTable moved = std::move(original);
  EXPECT_EQ(moved.values().data(), storage);  // handed over, not copied
  EXPECT_EQ(moved.at(1, 1), 4.0);
  EXPECT_EQ(moved.row(1)[0], 3.0);
  EXPECT_EQ(original.rows, 0u);     // NOLINT(bugprone-use-after-move): the state is specified
  EXPECT_EQ(original.columns, 0u);  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(original.values().empty());
  kinelab::io::CsvTable assigned;
  EXPECT_TRUE(assigned.values().empty());
  assigned = copy;
  EXPECT_EQ(assigned.at(0, 1), 2.0);
  EXPECT_EQ(assigned.names(), (std::vector<std::string>{"a", "b"}));
}

TEST(CsvTable, EmptyCellsAndNaNAreMissing) {
  const auto t = parse_csv("a,b,c,d\n,NaN,nan, \n1,,2,\n", "f.csv");
  ASSERT_EQ(t.rows, 2u);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_TRUE(std::isnan(t.at(0, c))) << "column " << c;
  EXPECT_EQ(t.at(1, 0), 1.0);
  EXPECT_TRUE(std::isnan(t.at(1, 1)));
  EXPECT_EQ(t.at(1, 2), 2.0);
  EXPECT_TRUE(std::isnan(t.at(1, 3)));  // trailing empty cell
}

TEST(CsvTable, AcceptsCrlfBomPlusSpacesQuotesAndBlankLines) {
  const auto t = parse_csv("\xEF\xBB\xBF\"frame\", \"a,b\" \r\n\r\n 7 , +2.5 \r\n\"8\",\"-1\"\r\n\r\n", "f.csv");
  ASSERT_EQ(t.names(), (std::vector<std::string>{"frame", "a,b"}));
  ASSERT_EQ(t.rows, 2u);
  EXPECT_EQ(t.at(0, 0), 7.0);
  EXPECT_EQ(t.at(0, 1), 2.5);
  EXPECT_EQ(t.at(1, 0), 8.0);
  EXPECT_EQ(t.at(1, 1), -1.0);
  EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{3, 4}));  // the blank line 2 is skipped
}

TEST(CsvTable, ParsesFullPrecisionExactly) {
  // std::from_chars is correctly rounded: these are the exact doubles of the literals.
  const auto t = parse_csv("v\n0.1\n2.2250738585072014e-308\n1.7976931348623157e308\n-0\n123456789012345678\n", "f.csv");
  ASSERT_EQ(t.rows, 5u);
  EXPECT_EQ(t.at(0, 0), 0.1);
  EXPECT_EQ(t.at(1, 0), 2.2250738585072014e-308);
  EXPECT_EQ(t.at(2, 0), 1.7976931348623157e308);
  EXPECT_TRUE(std::signbit(t.at(3, 0)));
  EXPECT_EQ(t.at(4, 0), 123456789012345678.0);
}

TEST(CsvTable, ShortDecimalsEqualFromChars) {
  // The reader's fast path for [-]digits[.digits] (<= 15 digits) must give the same double
  // as std::from_chars (correct rounding): 200000 random decimals of 1..15 digits with
  // 0..15 of them after the point, plus 16- and 17-digit ones (the from_chars path).
  std::mt19937_64 rng(77);
  std::string text = "v\n";
  std::vector<std::string> cells;
  for (int i = 0; i < 200000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 17);
    const int point = static_cast<int>(rng() % (digits + 1));
    std::string cell = (rng() & 1) ? "-" : "";
    for (int d = 0; d < digits; ++d) {
      if (d == digits - point && point > 0) cell += (d == 0 ? "0." : ".");
      cell.push_back(static_cast<char>('0' + rng() % 10));
    }
    cells.push_back(cell);
    text += cell + "\n";
  }
  const auto t = parse_csv(text, "f.csv");
  ASSERT_EQ(t.rows, cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    double expected = 0.0;
    std::from_chars(cells[i].data(), cells[i].data() + cells[i].size(), expected);
    ASSERT_EQ(std::memcmp(&expected, &t.values()[i], sizeof(double)), 0) << cells[i];
  }
}

TEST(CsvTable, TextColumnsKeepTheirCells) {
  CsvReadOptions options;
  options.text_columns = {0};
  const auto t = parse_csv("name,X\ncorner 1,1.5\n\"a,b\",2\n", "f.csv", options);
  ASSERT_EQ(t.rows, 2u);
  EXPECT_EQ(t.text_at(0, 0), "corner 1");
  EXPECT_EQ(t.text_at(1, 0), "a,b");
  EXPECT_TRUE(std::isnan(t.at(0, 0)));
  EXPECT_EQ(t.at(1, 1), 2.0);
  EXPECT_THROW(t.text_at(0, 1), kinelab::Error);
}

TEST(CsvTable, SeveralHeaderRows) {
  CsvReadOptions options;
  options.header_rows = 3;
  const auto t = parse_csv("scorer,s,s\nbodyparts,a,a\ncoords,x,y\n0,1,2\n", "f.csv", options);
  ASSERT_EQ(t.headers.size(), 3u);
  EXPECT_EQ(t.headers[1][1], "a");
  EXPECT_EQ(t.names()[2], "y");
  EXPECT_EQ(t.rows, 1u);
  EXPECT_EQ(t.line_numbers[0], 4u);
}

TEST(CsvTable, MalformedRowsNameFileAndLine) {
  EXPECT_EQ(error_of("a,b,c\n1,2,3\n1,2\n"), "f.csv:3: 2 cells, but the header has 3 columns");
  EXPECT_EQ(error_of("a,b\n1,2,3,4\n"), "f.csv:2: 4 cells, but the header has 2 columns");
  EXPECT_EQ(error_of("a,b\n1,2\n\n3,abc\n"), "f.csv:4: column 'b': 'abc' is not a number");
  EXPECT_EQ(error_of("a,b\n1,2.5x\n"), "f.csv:2: column 'b': '2.5x' is not a number");
  EXPECT_EQ(error_of("a,b\n1,2 3\n"), "f.csv:2: column 'b': '2 3' is not a number");
  EXPECT_EQ(error_of("a\n-\n"), "f.csv:2: column 'a': '-' is not a number");
  EXPECT_EQ(error_of("a\n1e999\n"), "f.csv:2: column 'a': '1e999' is out of the range of a double");
  EXPECT_EQ(error_of("a,b\n1,inf\n"),
            "f.csv:2: column 'b': 'inf' is not finite; leave the cell empty (or write NaN) for a missing value");
  EXPECT_EQ(error_of("a,b\n1,\"2\n"), "f.csv:2: column 'b': '\"2' is not a number");
}

TEST(CsvTable, MalformedHeaders) {
  EXPECT_EQ(error_of(""), "f.csv: the file is empty; expected a header row");
  EXPECT_EQ(error_of("\n\n"), "f.csv: the file is empty; expected a header row");
  CsvReadOptions three;
  three.header_rows = 3;
  EXPECT_EQ(error_of("scorer,s\nbodyparts,a\n", three), "f.csv:2: the file ends inside the header (3 header rows expected)");
  EXPECT_EQ(error_of("scorer,s,s\nbodyparts,a\ncoords,x,y\n", three),
            "f.csv: header row 2 has 2 cells, but the last header row has 3");
  EXPECT_EQ(error_of("\"a,b\n1\n"), "f.csv:1: a quoted cell is not closed on this line");
}

/// A 3 MiB table (blank lines sprinkled in) to exercise the multi-threaded parse.
std::string big_table(std::size_t rows) {
  std::string text = "frame,a,b,c\n";
  for (std::size_t r = 0; r < rows; ++r) {
    text += std::to_string(r) + "," + std::to_string(r * 0.25) + ",," + std::to_string(1e6 - r * 3.5) + "\n";
    if (r % 10007 == 0) text += "\n";
  }
  return text;
}

TEST(CsvTable, ThreadsGiveTheSameTableAndTheFirstError) {
  const std::string text = big_table(100000);
  ASSERT_GT(text.size(), 3u << 20);
  const auto one = parse_csv(text, "f.csv");
  CsvReadOptions three;
  three.threads = 3;
  const auto par = parse_csv(text, "f.csv", three);
  ASSERT_EQ(par.rows, 100000u);
  EXPECT_EQ(par.rows, one.rows);
  EXPECT_EQ(par.line_numbers, one.line_numbers);
  ASSERT_EQ(par.values().size(), one.values().size());
  for (std::size_t i = 0; i < one.values().size(); ++i)
    ASSERT_TRUE(par.values()[i] == one.values()[i] || (std::isnan(par.values()[i]) && std::isnan(one.values()[i]))) << i;
  EXPECT_EQ(par.at(99999, 0), 99999.0);
  EXPECT_EQ(par.where(99999), one.where(99999));

  // Errors near the end and near the start: both runs name the first one, at its line.
  std::string bad = text;
  const auto late = bad.rfind("99990,");
  bad.replace(late, 5, "x9990");
  const std::string late_error = error_of(bad);
  EXPECT_EQ(late_error.substr(0, 5), "f.csv");
  EXPECT_EQ(error_of(bad, three), late_error);
  const auto early = bad.find("\n5,");
  bad.replace(early + 1, 1, "y");
  const std::string early_error = error_of(bad);
  // Line 8: the header, row 0, a blank line, rows 1..4, then row 5.
  EXPECT_EQ(early_error, "f.csv:8: column 'frame': 'y' is not a number");
  EXPECT_EQ(error_of(bad, three), early_error);
}

TEST(CsvTable, HeaderOnlyHasNoRows) {
  const auto t = parse_csv("a,b\n", "f.csv");
  EXPECT_EQ(t.rows, 0u);
  EXPECT_EQ(t.columns, 2u);
}

TEST(CsvTable, ReadsFilesAndReportsMissingOnes) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "t.csv", "frame,v\n3,4\n");
  const auto t = kinelab::io::read_csv(dir / "t.csv");
  EXPECT_EQ(t.source, (dir / "t.csv").string());
  EXPECT_EQ(t.at(0, 1), 4.0);
  try {
    kinelab::io::read_csv(dir / "nope.csv");
    FAIL() << "no error for a missing file";
  } catch (const kinelab::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.csv: cannot open the file"), std::string::npos) << e.what();
  }
}

// read_csv maps a regular file into memory and reads anything else (a pipe, an empty
// file, a directory) through read_text_file: the same table, or the same messages, either way.
TEST(CsvTable, ReadsMappedFilesPipesAndEmptyFilesAlike) {
  kinelab::test::TempDir dir;
  std::string text = "frame,u,v\n";
  for (int f = 0; f < 20000; ++f) text += std::to_string(f) + "," + std::to_string(f * 0.25) + ",-1.5\n";
  kinelab::test::write_file(dir / "big.csv", text);
  kinelab::io::CsvReadOptions two_threads;
  two_threads.threads = 2;
  const auto mapped = kinelab::io::read_csv(dir / "big.csv", two_threads);
  const auto parsed = kinelab::io::parse_csv(text, "big.csv");
  ASSERT_EQ(mapped.rows, 20000u);
  EXPECT_TRUE(std::ranges::equal(mapped.values(), parsed.values()));
  EXPECT_EQ(mapped.line_numbers, parsed.line_numbers);

  const auto fifo = dir / "pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { kinelab::test::write_file(fifo, text); });
  const auto piped = kinelab::io::read_csv(fifo);
  writer.join();
  EXPECT_TRUE(std::ranges::equal(piped.values(), parsed.values()));

  kinelab::test::write_file(dir / "empty.csv", "");
  try {
    kinelab::io::read_csv(dir / "empty.csv");
    FAIL() << "no error for an empty file";
  } catch (const kinelab::DataError& e) {
    EXPECT_STREQ(e.what(), ((dir / "empty.csv").string() + ": the file is empty; expected a header row").c_str());
  }
  std::filesystem::create_directory(dir / "folder.csv");
  try {
    kinelab::io::read_csv(dir / "folder.csv");
    FAIL() << "no error for a directory";
  } catch (const kinelab::DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "folder.csv").string() + ": read error (", 0), 0u) << e.what();
  }
}

}  // namespace
