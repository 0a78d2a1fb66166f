// kinelab::io::unterminated_last_line: the warning for a file whose last line has no line end
// (a file cut short while it was written looks like this; docs/reliability.md).
#include <string>

#include <gtest/gtest.h>

#include <kinelab/io/line_end_check.hpp>

#include "support/test_support.hpp"

namespace {

std::filesystem::path write(const kinelab::test::TempDir& dir, const std::string& name, const std::string& bytes) {
  const auto path = dir / name;
  kinelab::test::write_file(path, bytes);
  return path;
}

TEST(LineEndCheck, AFileCutMidLineIsNamedAtItsLastRow) {
  kinelab::test::TempDir dir;
  const auto file = write(dir, "cut.csv", "frame,a_x,a_y\n0,1,2\n1,1.5,2");
  const auto warning = kinelab::io::unterminated_last_line(file, "cut.csv:3");
  ASSERT_TRUE(warning.has_value());
  EXPECT_EQ(warning->rfind("cut.csv:3: the last line has no line end", 0), 0u) << *warning;
}

TEST(LineEndCheck, LineEndsEmptyAndMissingFilesGiveNoWarning) {
  kinelab::test::TempDir dir;
  EXPECT_FALSE(kinelab::io::unterminated_last_line(write(dir, "lf.csv", "frame\n0\n"), "lf.csv:2"));
  EXPECT_FALSE(kinelab::io::unterminated_last_line(write(dir, "crlf.csv", "frame\r\n0\r\n"), "crlf.csv:2"));
  EXPECT_FALSE(kinelab::io::unterminated_last_line(write(dir, "empty.csv", ""), "empty.csv:1"));
  EXPECT_FALSE(kinelab::io::unterminated_last_line(dir / "absent.csv", "absent.csv:1"));
}

TEST(LineEndCheck, ACarriageReturnWithoutItsLineFeedIsCut) {
  // CRLF cut between its two bytes: the file ended inside the line end.
  kinelab::test::TempDir dir;
  EXPECT_TRUE(kinelab::io::unterminated_last_line(write(dir, "cr.csv", "frame\r\n0\r"), "cr.csv:2"));
}

}  // namespace
