// kinelab's 3D and series CSV formats: exact write -> read round trips, fps inference,
// and the messages of malformed files.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <streambuf>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/csv_writer.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/io/points3d_csv.hpp>
#include <kinelab/io/series_csv.hpp>

namespace {

using kinelab::Points3D;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

Points3D random_points(double fps, double t0_s, std::int64_t first_frame, Eigen::Index frames, unsigned seed) {
  Points3D p;
  p.landmarks = {"head", "right_knee", "left_toe"};
  p.fps = fps;
  p.t0_s = t0_s;
  p.first_frame = first_frame;
  p.resize_missing(frames);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), res(0.0, 4.0);
  std::uniform_int_distribution<int> cams(2, 4), miss(0, 9);
  for (Eigen::Index f = 0; f < frames; ++f)
    for (Eigen::Index l = 0; l < 3; ++l) {
      if (miss(rng) == 0) continue;  // ~10 % missing
      p.at(f, l) = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
      p.residual_px(f, l) = res(rng);
      p.cameras_used(f, l) = static_cast<std::uint8_t>(cams(rng));
    }
  return p;
}

kinelab::io::CsvTable table_of(const std::string& text) { return kinelab::io::parse_csv(text, "p.csv"); }

void expect_identical(const Points3D& a, const Points3D& b) {
  ASSERT_EQ(a.landmarks, b.landmarks);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_TRUE(same_bits(a.fps, b.fps)) << a.fps << " vs " << b.fps;
  EXPECT_TRUE(same_bits(a.t0_s, b.t0_s)) << a.t0_s << " vs " << b.t0_s;
  ASSERT_EQ(a.frames(), b.frames());
  for (Eigen::Index f = 0; f < a.frames(); ++f) {
    for (Eigen::Index c = 0; c < a.xyz_m.cols(); ++c)
      ASSERT_TRUE(same_bits(a.xyz_m(f, c), b.xyz_m(f, c)) || (std::isnan(a.xyz_m(f, c)) && std::isnan(b.xyz_m(f, c))))
          << "frame " << f << " column " << c;
    for (Eigen::Index l = 0; l < a.landmark_count(); ++l) {
      ASSERT_TRUE(same_bits(a.residual_px(f, l), b.residual_px(f, l)) ||
                  (std::isnan(a.residual_px(f, l)) && std::isnan(b.residual_px(f, l))));
      ASSERT_EQ(a.cameras_used(f, l), b.cameras_used(f, l));
    }
  }
}

TEST(Points3dCsv, RoundTripIsExactWithInferredFps) {
  // 100 Hz, 59.94 Hz (60000/1001, the NTSC form), 250 Hz from a negative frame, 123.25 Hz.
  const std::vector<double> rates{100.0, 60000.0 / 1001.0, 250.0, 123.25};
  const std::vector<std::int64_t> firsts{0, 17, -40, 3};
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const double t0 = static_cast<double>(firsts[i]) / rates[i];
    const Points3D p = random_points(rates[i], t0, firsts[i], 500, static_cast<unsigned>(i));
    std::ostringstream points_text, residuals_text;
    kinelab::io::write_points3d_csv(points_text, p);
    kinelab::io::write_residuals_csv(residuals_text, p);
    kinelab::io::Points3dReadReport report;
    Points3D back = kinelab::io::read_points3d_csv(table_of(points_text.str()), {}, &report);
    kinelab::io::read_residuals_csv(kinelab::io::parse_csv(residuals_text.str(), "r.csv"), back);
    EXPECT_TRUE(report.fps_inferred);
    EXPECT_TRUE(report.time_exact) << rates[i];
    expect_identical(p, back);
  }
}

TEST(Points3dCsv, ThreadsDoNotChangeTheOutput) {
  // 10000 rows = several 2048-row chunks per thread.
  const Points3D p = random_points(150.0, -2.14, -321, 10000, 11);
  std::ostringstream one, three, r_one, r_three;
  kinelab::io::write_points3d_csv(one, p, 1);
  kinelab::io::write_points3d_csv(three, p, 3);
  kinelab::io::write_residuals_csv(r_one, p, 1);
  kinelab::io::write_residuals_csv(r_three, p, 3);
  EXPECT_EQ(one.str(), three.str());
  EXPECT_EQ(r_one.str(), r_three.str());
  EXPECT_EQ(kinelab::io::parse_csv(one.str(), "p.csv").rows, 10000u);
}

// The rows are formatted in chunks by several threads and written in order; 30000 rows of 3
// landmarks are 8 chunks. Reference: the same rows built cell by cell with append_number /
// append_fixed (time_s with kinelab::time_text), one string, no chunks (the documented layout).
std::string reference_points_csv(const Points3D& p, int decimals) {
  std::string text = "frame,time_s,head_X,head_Y,head_Z,right_knee_X,right_knee_Y,right_knee_Z,left_toe_X,"
                     "left_toe_Y,left_toe_Z\n";
  for (Eigen::Index f = 0; f < p.frames(); ++f) {
    kinelab::io::append_number(text, static_cast<std::int64_t>(p.first_frame + f));
    text += ',';
    text += kinelab::time_text(p.time_s(f));  // 15 significant digits
    for (Eigen::Index c = 0; c < p.xyz_m.cols(); ++c) {
      text += ',';
      if (decimals >= 0) kinelab::io::append_fixed(text, p.xyz_m(f, c), decimals);
      else kinelab::io::append_number(text, p.xyz_m(f, c));
    }
    text += '\n';
  }
  return text;
}

std::string reference_residuals_csv(const Points3D& p, int decimals) {
  std::string text = "frame,time_s,head_residual_px,head_cameras,right_knee_residual_px,right_knee_cameras,"
                     "left_toe_residual_px,left_toe_cameras\n";
  for (Eigen::Index f = 0; f < p.frames(); ++f) {
    kinelab::io::append_number(text, static_cast<std::int64_t>(p.first_frame + f));
    text += ',';
    text += kinelab::time_text(p.time_s(f));  // 15 significant digits
    for (Eigen::Index l = 0; l < p.landmark_count(); ++l) {
      text += ',';
      if (decimals >= 0) kinelab::io::append_fixed(text, p.residual_px(f, l), decimals);
      else kinelab::io::append_number(text, p.residual_px(f, l));
      text += ',';
      kinelab::io::append_number(text, static_cast<std::int64_t>(p.cameras_used(f, l)));
    }
    text += '\n';
  }
  return text;
}

TEST(Points3dCsv, ChunksAreWrittenInOrderWithAnyNumberOfThreads) {
  const Points3D p = random_points(150.0, -2.14, -321, 30000, 5);
  for (int decimals : {-1, 9}) {
    const std::string points = reference_points_csv(p, decimals);
    const std::string residuals = reference_residuals_csv(p, decimals < 0 ? -1 : 7);
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
      std::ostringstream out, res;
      kinelab::io::write_points3d_csv(out, p, threads, decimals);
      kinelab::io::write_residuals_csv(res, p, threads, decimals < 0 ? -1 : 7);
      EXPECT_TRUE(out.str() == points) << threads << " threads, decimals " << decimals;
      EXPECT_TRUE(res.str() == residuals) << threads << " threads, decimals " << decimals;
    }
  }
}

/// A stream buffer that accepts `capacity` bytes, then fails (a full disk).
class FullDiskBuf final : public std::streambuf {
 public:
  explicit FullDiskBuf(std::size_t capacity) : left_(capacity) {}

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    const auto take = std::min<std::size_t>(left_, static_cast<std::size_t>(n));
    left_ -= take;
    return static_cast<std::streamsize>(take);
  }
  int_type overflow(int_type c) override { return left_-- > 0 ? traits_type::not_eof(c) : traits_type::eof(); }

 private:
  std::size_t left_;
};

TEST(Points3dCsv, AFailingStreamThrowsWithAnyNumberOfThreads) {
  const Points3D p = random_points(100.0, 0.0, 0, 30000, 6);
  for (unsigned threads : {1u, 2u, 4u}) {
    FullDiskBuf buf(100000);  // fails in the first chunks, while other threads are formatting
    std::ostream out(&buf);
    try {
      kinelab::io::write_points3d_csv(out, p, threads, 6);
      ADD_FAILURE() << "no error with " << threads << " threads";
    } catch (const kinelab::Error& e) {
      EXPECT_STREQ(e.what(), "CSV output failed (disk full or the file could not be written)");
    }
  }
}

TEST(Points3dCsv, WritesTheDocumentedLayout) {
  Points3D p;
  p.landmarks = {"a"};
  p.fps = 100.0;
  p.t0_s = 0.0;
  p.first_frame = 0;
  p.resize_missing(2);
  p.at(0, 0) = Eigen::Vector3d(0.1, -2.0, 3.5);
  p.residual_px(0, 0) = 0.25;
  p.cameras_used(0, 0) = 2;
  std::ostringstream points_text, residuals_text;
  kinelab::io::write_points3d_csv(points_text, p);
  kinelab::io::write_residuals_csv(residuals_text, p);
  EXPECT_EQ(points_text.str(), "frame,time_s,a_X,a_Y,a_Z\n0,0,0.1,-2,3.5\n1,0.01,,,\n");
  EXPECT_EQ(residuals_text.str(), "frame,time_s,a_residual_px,a_cameras\n0,0,0.25,2\n1,0.01,,0\n");
}

TEST(Points3dCsv, SkippedFramesBecomeMissingRows) {
  const auto p = kinelab::io::read_points3d_csv(table_of("frame,time_s,a_X,a_Y,a_Z\n10,0.1,1,2,3\n13,0.13,4,5,6\n"), {});
  EXPECT_EQ(p.first_frame, 10);
  ASSERT_EQ(p.frames(), 4);
  EXPECT_EQ(p.fps, 100.0);
  EXPECT_EQ(p.t0_s, 0.1);
  EXPECT_TRUE(p.has(0, 0));
  EXPECT_FALSE(p.has(1, 0));
  EXPECT_FALSE(p.has(2, 0));
  EXPECT_EQ(p.at(3, 0), Eigen::Vector3d(4, 5, 6));
}

TEST(Points3dCsv, WithoutTimeNeedsFpsAndUnitsScale) {
  EXPECT_THROW(kinelab::io::read_points3d_csv(table_of("frame,a_x,a_y,a_z\n0,1,2,3\n"), {}), kinelab::DataError);
  kinelab::io::Points3dReadOptions options;
  options.fps = 50.0;
  options.metres_per_unit = 1e-3;
  const auto p = kinelab::io::read_points3d_csv(table_of("frame,a_x,a_y,a_z\n5,1000,2000,-500\n6,,,\n"), options);
  EXPECT_EQ(p.fps, 50.0);
  EXPECT_EQ(p.t0_s, 5.0 / 50.0);
  EXPECT_DOUBLE_EQ(p.at(0, 0).x(), 1.0);
  EXPECT_DOUBLE_EQ(p.at(0, 0).z(), -0.5);
  EXPECT_FALSE(p.has(1, 0));
}

std::string error_of(const std::string& text, kinelab::io::Points3dReadOptions options = {}) {
  try {
    kinelab::io::read_points3d_csv(table_of(text), options);
  } catch (const kinelab::DataError& e) {
    return e.what();
  }
  return "";
}

TEST(Points3dCsv, RefusesMalformedFiles) {
  EXPECT_EQ(error_of("time_s,a_X,a_Y,a_Z\n0,1,2,3\n"),
            "p.csv:1: the first column must be 'frame' (header frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z,"
            "...), found 'time_s'");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y\n0,0,1,2\n"),
            "p.csv:1: expected frame,time_s followed by <landmark>_X,<landmark>_Y,<landmark>_Z triplets, found 4 "
            "columns");
  EXPECT_EQ(error_of("frame,time_s,a_X,b_Y,a_Z\n0,0,1,2,3\n"),
            "p.csv:1: column 4 'b_Y' should be 'a_Y' (it follows 'a_X')");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z,a_X,a_Y,a_Z\n0,0,1,2,3,4,5,6\n"),
            "p.csv:1: landmark 'a' appears twice in the header");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z\n0,0,1,2,3\n0,0.01,1,2,3\n"),
            "p.csv:3: frame 0 follows frame 0; frame numbers must increase from row to row");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z\n0,0,1,2,3\n1.5,0.01,1,2,3\n"),
            "p.csv:3: frame number 1.5 in column 'frame' is not a whole number");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z\n0,0,1,2,3\n1,0.25,1,2,3\n2,1,1,2,3\n3,0.75,1,2,3\n"),
            "p.csv:4: time_s 1 of frame 2 does not fit evenly spaced frames at 4 Hz (off by 0.5 s); frames must "
            "be evenly spaced in time");
  kinelab::io::Points3dReadOptions wrong_fps;
  wrong_fps.fps = 50.0;
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z\n0,0,1,2,3\n1,0.01,1,2,3\n", wrong_fps),
            "p.csv:3: time_s 0.01 of frame 1 does not fit evenly spaced frames at 50 Hz (off by 0.01 s); check `fps`");
  EXPECT_EQ(error_of("frame,time_s,a_X,a_Y,a_Z\n"), "p.csv: no data rows after the header");
}

TEST(SeriesCsv, MergesSetsOnOneTimeBaseAndWritesUnits) {
  kinelab::SeriesSet a, b;
  a.fps = b.fps = 100.0;
  a.first_frame = 0;
  a.t0_s = 0.0;
  a.series = {{"knee_angle", "deg", "knee flexion"}};
  a.values.resize(3, 1);
  a.values << 170.5, kNaN, 168.25;
  b.first_frame = 1;
  b.t0_s = 0.01;
  b.series = {{"hip_wx", "deg/s", "hip angular velocity \"x\""}, {"hip_flag", "1", "interpolated"}};
  b.values.resize(3, 2);
  b.values << 1, 0, 2, 1, 3, 0;
  ASSERT_TRUE(kinelab::io::same_time_base(a, b));
  std::ostringstream csv, json;
  kinelab::io::write_series_csv(csv, {&a, &b});
  kinelab::io::write_series_json(json, {&a, &b}, "series.csv");
  EXPECT_EQ(csv.str(),
            "frame,time_s,knee_angle,hip_wx,hip_flag\n"
            "0,0,170.5,,\n"
            "1,0.01,,1,0\n"
            "2,0.02,168.25,2,1\n"
            "3,0.03,,3,0\n");
  EXPECT_EQ(json.str(),
            "{\n  \"file\": \"series.csv\",\n  \"fps\": 100,\n  \"t0_s\": 0,\n  \"first_frame\": 0,\n  \"frames\": 4,\n"
            "  \"columns\": [\n"
            "    {\"name\": \"frame\", \"unit\": \"1\", \"description\": \"frame number on the capture's time base\"},\n"
            "    {\"name\": \"time_s\", \"unit\": \"s\", \"description\": \"time of the frame\"},\n"
            "    {\"name\": \"knee_angle\", \"unit\": \"deg\", \"description\": \"knee flexion\"},\n"
            "    {\"name\": \"hip_wx\", \"unit\": \"deg/s\", \"description\": \"hip angular velocity \\\"x\\\"\"},\n"
            "    {\"name\": \"hip_flag\", \"unit\": \"1\", \"description\": \"interpolated\"}\n"
            "  ]\n}\n");
  // The JSON parses (Python's json module as an independent check is in the pipeline test).
  kinelab::SeriesSet c = a;
  c.fps = 50.0;
  EXPECT_FALSE(kinelab::io::same_time_base(a, c));
  std::ostringstream bad;
  EXPECT_THROW(kinelab::io::write_series_csv(bad, {&a, &c}), kinelab::Error);
  EXPECT_THROW(kinelab::io::write_series_csv(bad, {&a, &a}), kinelab::Error);  // repeated name
}

}  // namespace
