// kinelab's Euler sequences against scipy.spatial.transform.Rotation (upper case =
// intrinsic): the stored fixture made by fixtures/make_scipy_euler.py (25 rotations per
// sequence and direction), a check that it is what the installed scipy produces, and a
// larger set (500 per sequence and direction) made by the same script at test time.
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <kinelab/math/euler.hpp>

#include "support/test_support.hpp"

namespace km = kinelab::math;

namespace {

struct Row {
  std::string kind, sequence;
  Eigen::Matrix3d r;
  Eigen::Vector3d angles;
};

std::vector<Row> read_fixture(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string field;
    Row row;
    std::getline(s, row.kind, ',');
    std::getline(s, row.sequence, ',');
    std::vector<double> v;
    while (std::getline(s, field, ',')) v.push_back(std::stod(field));
    if (v.size() != 12) throw std::runtime_error("bad fixture line: " + line);
    for (int k = 0; k < 9; ++k) row.r(k / 3, k % 3) = v[static_cast<std::size_t>(k)];
    row.angles = Eigen::Vector3d(v[9], v[10], v[11]);
    rows.push_back(row);
  }
  return rows;
}

std::filesystem::path fixture() { return kinelab::test::source_dir() / "tests/euler/fixtures/scipy_euler.csv"; }

// Angle difference modulo 2π (−π and π are the same first/third angle).
double angle_diff(double a, double b) { return std::abs(km::wrap_to_pi(a - b)); }

// Requirement: the paper's sequence (XYX) and XYZ, ZXY, YXZ agree with scipy to 1e-9 rad;
// all 12 are checked. Both sides evaluate atan2 on the same double-precision matrix; the
// measured worst difference is printed.
void check_as_euler(const std::vector<Row>& rows, const char* label) {
  std::map<std::string, double> worst;
  for (const Row& row : rows) {
    if (row.kind != "as_euler") continue;
    const auto seq = km::parse_euler_sequence(row.sequence);
    ASSERT_TRUE(seq);
    const km::EulerAngles e = km::matrix_to_euler(*seq, row.r);
    ASSERT_FALSE(e.gimbal_lock);
    double d = 0.0;
    for (int k = 0; k < 3; ++k) d = std::max(d, angle_diff(e.angles_rad[k], row.angles[k]));
    worst[row.sequence] = std::max(worst[row.sequence], d);
  }
  ASSERT_EQ(worst.size(), 12u);
  for (const auto& [seq, d] : worst) {
    EXPECT_LT(d, 1e-9) << seq;
    std::printf("%s: scipy as_euler %s: max |angle difference| = %.3g rad\n", label, seq.c_str(), d);
  }
}

void check_from_euler(const std::vector<Row>& rows) {
  std::map<std::string, double> worst;
  for (const Row& row : rows) {
    if (row.kind != "from_euler") continue;
    const auto seq = km::parse_euler_sequence(row.sequence);
    ASSERT_TRUE(seq);
    // Matrix entries are in [−1, 1]; scipy goes through a quaternion, so they differ by ~1e-16.
    worst[row.sequence] =
        std::max(worst[row.sequence], (km::euler_to_matrix(*seq, row.angles) - row.r).cwiseAbs().maxCoeff());
    // and back: scipy's angles are in kinelab's canonical range
    const km::EulerAngles e = km::matrix_to_euler(*seq, row.r);
    for (int k = 0; k < 3; ++k) EXPECT_LT(angle_diff(e.angles_rad[k], row.angles[k]), 1e-9) << row.sequence;
  }
  ASSERT_EQ(worst.size(), 12u);
  for (const auto& [seq, d] : worst) EXPECT_LT(d, 1e-14) << seq;
}

}  // namespace

TEST(EulerScipy, StoredFixtureAgrees) {
  const auto rows = read_fixture(fixture());
  ASSERT_EQ(rows.size(), 600u);
  check_as_euler(rows, "fixture");
  check_from_euler(rows);
}

TEST(EulerScipy, LargerSetFromScipyAtTestTimeAgrees) {
  kinelab::test::TempDir dir;
  const auto script = kinelab::test::source_dir() / "tests/euler/fixtures/make_scipy_euler.py";
  const auto result =
      kinelab::test::run({kinelab::test::python(), script.string(), (dir / "large.csv").string(), "500"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto rows = read_fixture(dir / "large.csv");
  ASSERT_EQ(rows.size(), 12000u);
  check_as_euler(rows, "test-time set");
  check_from_euler(rows);
}

TEST(EulerScipy, FixtureIsWhatScipyProducesNow) {
  // Re-run the generator with the installed scipy and compare (guards against an edited or
  // stale fixture). Values are printed with 17 digits, so they must match to rounding.
  kinelab::test::TempDir dir;
  const auto script = kinelab::test::source_dir() / "tests/euler/fixtures/make_scipy_euler.py";
  const auto result = kinelab::test::run({kinelab::test::python(), script.string(), (dir / "now.csv").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto now = read_fixture(dir / "now.csv");
  const auto stored = read_fixture(fixture());
  ASSERT_EQ(now.size(), stored.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    ASSERT_EQ(now[i].sequence, stored[i].sequence);
    EXPECT_LT((now[i].r - stored[i].r).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((now[i].angles - stored[i].angles).cwiseAbs().maxCoeff(), 1e-12);
  }
}
