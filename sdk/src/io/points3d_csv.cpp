#include "kinelab/io/points3d_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <ostream>
#include <set>
#include <vector>

#include "kinelab/error.hpp"
#include "kinelab/io/csv_writer.hpp"
#include "kinelab/io/frame_rows.hpp"
#include "number_text.hpp"
#include "ordered_row_writer.hpp"

namespace kinelab::io {
namespace {

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// "<landmark>_<axis>" with the axis letter in either case, or an empty string.
std::string landmark_of(const std::string& name, char axis) {
  if (name.size() < 3 || name[name.size() - 2] != '_') return {};
  const char c = name.back();
  if (c != axis && c != static_cast<char>(axis - 'a' + 'A')) return {};
  return name.substr(0, name.size() - 2);
}

std::string suffix_of(const std::string& name, const std::string& suffix) {
  if (name.size() <= suffix.size() || lower(name.substr(name.size() - suffix.size())) != suffix) return {};
  return name.substr(0, name.size() - suffix.size());
}

std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

/// Largest |t0 + row/fps − time| over the rows, and whether every time is t0 + row/fps as
/// the writer writes it (15 significant digits, detail::put_time).
std::pair<double, bool> time_fit(const std::vector<double>& times, const std::vector<std::int64_t>& rows, double t0,
                                 double fps, std::size_t* worst_row) {
  double worst = 0.0;
  bool exact = true;
  for (std::size_t r = 0; r < times.size(); ++r) {
    const double predicted = t0 + static_cast<double>(rows[r]) / fps;
    if (detail::time_as_written(predicted) != times[r]) exact = false;
    const double err = std::fabs(predicted - times[r]);
    if (err > worst) {
      worst = err;
      if (worst_row) *worst_row = r;
    }
  }
  return {worst, exact};
}

}  // namespace

namespace {

std::string header_line(const std::vector<std::string>& names) {
  std::string line;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) line.push_back(',');
    append_cell_text(line, names[i]);
  }
  line.push_back('\n');
  return line;
}

/// Writes `frame,time_s` of row `f` (at most kFrameAndTimeChars characters).
char* put_frame_and_time(char* p, const Points3D& points, Eigen::Index f) {
  p = detail::put_integer(p, points.first_frame + f);
  *p++ = ',';
  return detail::put_time(p, points.time_s(f));
}
constexpr std::size_t kFrameAndTimeChars = 2 * detail::kMaxNumberChars + 1;

}  // namespace

void write_points3d_csv(std::ostream& out, const Points3D& points, unsigned threads, int decimals) {
  std::vector<std::string> header{"frame", "time_s"};
  for (const auto& l : points.landmarks) {
    header.push_back(l + "_X");
    header.push_back(l + "_Y");
    header.push_back(l + "_Z");
  }
  const Eigen::Index n = points.landmark_count(), cols = 3 * n;
  if (points.xyz_m.cols() != cols)
    throw Error("write_points3d_csv: xyz_m has " + std::to_string(points.xyz_m.cols()) + " columns for " +
                std::to_string(n) + " landmarks");
  if (decimals > 15) throw Error("write_points3d_csv: decimals must be 0..15");
  const std::string head = header_line(header);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  const std::size_t row_bound = kFrameAndTimeChars + static_cast<std::size_t>(cols) * (1 + detail::kMaxNumberChars) + 1;
  detail::write_rows_in_order(out, points.frames(), row_bound, threads, [&](char* p, Eigen::Index b, Eigen::Index e) {
    for (Eigen::Index f = b; f < e; ++f) {
      p = put_frame_and_time(p, points, f);
      const double* row = points.xyz_m.data() + f * cols;
      for (Eigen::Index l = 0; l < n; ++l) {
        const double* xyz = row + 3 * l;
        // A point is missing as a whole (NaN in any coordinate): three empty cells.
        if (std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2])) {
          std::memcpy(p, ",,,", 3);
          p += 3;
          continue;
        }
        for (int a = 0; a < 3; ++a) {
          *p++ = ',';
          p = decimals >= 0 ? detail::put_fixed(p, xyz[a], decimals) : detail::put_shortest(p, xyz[a]);
        }
      }
      *p++ = '\n';
    }
    return p;
  });
}

void write_residuals_csv(std::ostream& out, const Points3D& points, unsigned threads, int decimals) {
  std::vector<std::string> header{"frame", "time_s"};
  for (const auto& l : points.landmarks) {
    header.push_back(l + "_residual_px");
    header.push_back(l + "_cameras");
  }
  const Eigen::Index n = points.landmark_count();
  const bool have_residuals = points.residual_px.rows() == points.frames() && points.residual_px.cols() == n;
  const bool have_cameras = points.cameras_used.rows() == points.frames() && points.cameras_used.cols() == n;
  if (decimals > 15) throw Error("write_residuals_csv: decimals must be 0..15");
  const std::string head = header_line(header);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  const std::size_t row_bound = kFrameAndTimeChars + static_cast<std::size_t>(n) * (2 + 2 * detail::kMaxNumberChars) + 1;
  detail::write_rows_in_order(out, points.frames(), row_bound, threads, [&](char* p, Eigen::Index b, Eigen::Index e) {
    for (Eigen::Index f = b; f < e; ++f) {
      p = put_frame_and_time(p, points, f);
      for (Eigen::Index l = 0; l < n; ++l) {
        *p++ = ',';
        if (have_residuals) {
          const double r = points.residual_px(f, l);
          p = decimals >= 0 ? detail::put_fixed(p, r, decimals) : detail::put_number(p, r);
        }
        *p++ = ',';
        p = detail::put_integer(p, have_cameras ? points.cameras_used(f, l) : 0);
      }
      *p++ = '\n';
    }
    return p;
  });
}

Points3D read_points3d_csv(const CsvTable& table, const Points3dReadOptions& options, Points3dReadReport* report) {
  const auto& names = table.names();
  const std::string at = table.source + ":1";
  if (names.empty() || lower(names[0]) != "frame")
    throw DataError(at + ": the first column must be 'frame' (header frame,time_s,<landmark>_X,<landmark>_Y,"
                    "<landmark>_Z,...), found '" + (names.empty() ? std::string() : names[0]) + "'");
  const bool has_time = names.size() > 1 && lower(names[1]) == "time_s";
  const std::size_t first = has_time ? 2 : 1;
  if (names.size() <= first || (names.size() - first) % 3 != 0)
    throw DataError(at + ": expected frame" + std::string(has_time ? ",time_s" : "") +
                    " followed by <landmark>_X,<landmark>_Y,<landmark>_Z triplets, found " +
                    std::to_string(names.size()) + " columns");
  Points3D points;
  std::set<std::string> seen;
  for (std::size_t c = first; c < names.size(); c += 3) {
    const std::string landmark = landmark_of(names[c], 'x');
    if (landmark.empty())
      throw DataError(at + ": column " + std::to_string(c + 1) + " '" + names[c] + "' should be '<landmark>_X'");
    for (std::size_t k = 1; k < 3; ++k)
      if (landmark_of(names[c + k], k == 1 ? 'y' : 'z') != landmark)
        throw DataError(at + ": column " + std::to_string(c + k + 1) + " '" + names[c + k] + "' should be '" +
                        landmark + (k == 1 ? "_Y'" : "_Z'") + " (it follows '" + names[c] + "')");
    if (!seen.insert(landmark).second)
      throw DataError(at + ": landmark '" + landmark + "' appears twice in the header");
    points.landmarks.push_back(landmark);
  }

  const auto frames = frame_rows(table, 0);
  points.first_frame = frames.first_frame;
  Points3dReadReport local;
  Points3dReadReport& rep = report ? *report : local;
  rep = {};
  if (!has_time) {
    if (!(options.fps > 0.0))
      throw DataError(table.source + ": the file has no time_s column; set `fps` to the frame rate");
    points.fps = options.fps;
    points.t0_s = static_cast<double>(points.first_frame) / points.fps;
  } else {
    std::vector<double> times(table.rows);
    const auto values = table.values();  // one span for the loop (at() is for a few cells)
    for (std::size_t r = 0; r < table.rows; ++r) {
      times[r] = values[r * table.columns + 1];
      if (std::isnan(times[r])) throw DataError(table.where(r) + ": time_s is empty");
    }
    points.t0_s = times[0];
    std::vector<double> candidates;
    if (options.fps > 0.0) {
      candidates.push_back(options.fps);
    } else {
      const double span_s = times.back() - times.front();
      const auto span_frames = static_cast<double>(frames.row_of.back());
      if (table.rows < 2 || !(span_s > 0.0))
        throw DataError(table.where(table.rows - 1) + ": time_s must increase over at least two rows to infer the "
                        "frame rate; set `fps`");
      const double estimate = span_frames / span_s;
      candidates = {std::round(estimate), std::round(estimate * 1000.0) / 1000.0,
                    std::round(estimate * 1001.0 / 1000.0) * 1000.0 / 1001.0, estimate};
      rep.fps_inferred = true;
    }
    double best_error = std::numeric_limits<double>::infinity();
    for (double c : candidates) {
      if (!(c > 0.0)) continue;
      // time_s holds 15 significant digits: when the first time is first_frame / fps as
      // written, that (the time base of the frame numbers) is t0, to the last bit.
      const double t0 = static_cast<double>(points.first_frame) / c;
      const double t0_c = detail::time_as_written(t0) == times[0] ? t0 : times[0];
      const auto [error, exact] = time_fit(times, frames.row_of, t0_c, c, nullptr);
      if (exact) {
        points.t0_s = t0_c;
        points.fps = c;
        best_error = error;
        rep.time_exact = true;
        break;
      }
      if (error < best_error) {
        best_error = error;
        points.fps = c;
        points.t0_s = t0_c;
      }
    }
    rep.max_time_error_s = best_error;
    if (!rep.time_exact && !(best_error <= 1e-6)) {
      // Report against the first (simplest) candidate: the rate a person would expect.
      std::size_t worst_row = 0;
      const double fps = candidates.front();
      const double error = time_fit(times, frames.row_of, points.t0_s, fps, &worst_row).first;
      throw DataError(table.where(worst_row) + ": time_s " + number_text(times[worst_row]) + " of frame " +
                      std::to_string(points.first_frame + frames.row_of[worst_row]) +
                      " does not fit evenly spaced frames at " + number_text(fps) + " Hz (off by " +
                      number_text(error) + " s)" +
                      (options.fps > 0.0 ? "; check `fps`" : "; frames must be evenly spaced in time"));
    }
  }

  points.resize_missing(static_cast<Eigen::Index>(frames.frames));
  const Eigen::Index n = points.landmark_count();
  const double scale = options.metres_per_unit;
  const double* const values = table.values().data();  // once: values() is not inline
  for (std::size_t r = 0; r < table.rows; ++r) {
    const double* in = values + r * table.columns + first;
    double* out = points.xyz_m.data() + frames.row_of[r] * 3 * n;
    for (Eigen::Index l = 0; l < n; ++l) {
      const double x = in[3 * l], y = in[3 * l + 1], z = in[3 * l + 2];
      if (std::isnan(x) || std::isnan(y) || std::isnan(z)) continue;  // missing as a whole
      out[3 * l] = scale == 1.0 ? x : x * scale;
      out[3 * l + 1] = scale == 1.0 ? y : y * scale;
      out[3 * l + 2] = scale == 1.0 ? z : z * scale;
    }
  }
  return points;
}

void read_residuals_csv(const CsvTable& table, Points3D& points) {
  const auto& names = table.names();
  const std::string at = table.source + ":1";
  if (names.empty() || lower(names[0]) != "frame")
    throw DataError(at + ": the first column must be 'frame' (header frame,time_s,<landmark>_residual_px,"
                    "<landmark>_cameras,...)");
  const Eigen::Index n = points.landmark_count();
  std::vector<std::size_t> residual_col(static_cast<std::size_t>(n)), cameras_col(static_cast<std::size_t>(n));
  for (Eigen::Index l = 0; l < n; ++l) {
    const auto& lm = points.landmarks[static_cast<std::size_t>(l)];
    bool r_found = false, c_found = false;
    for (std::size_t c = 1; c < names.size(); ++c) {
      if (suffix_of(names[c], "_residual_px") == lm) {
        residual_col[static_cast<std::size_t>(l)] = c;
        r_found = true;
      }
      if (suffix_of(names[c], "_cameras") == lm) {
        cameras_col[static_cast<std::size_t>(l)] = c;
        c_found = true;
      }
    }
    if (!r_found || !c_found)
      throw DataError(at + ": no '" + lm + (r_found ? "_cameras" : "_residual_px") +
                      "' column; the residuals file must have both columns for every landmark of the points file");
  }
  const auto frames = frame_rows(table, 0);
  for (std::size_t r = 0; r < table.rows; ++r) {
    const auto cells = table.row(r);
    const std::int64_t row = frames.first_frame + frames.row_of[r] - points.first_frame;
    if (row < 0 || row >= points.frames())
      throw DataError(table.where(r) + ": frame " + std::to_string(frames.first_frame + frames.row_of[r]) +
                      " is not among the points file's frames " + std::to_string(points.first_frame) + ".." +
                      std::to_string(points.first_frame + points.frames() - 1));
    for (Eigen::Index l = 0; l < n; ++l) {
      points.residual_px(row, l) = cells[residual_col[static_cast<std::size_t>(l)]];
      const double cams = cells[cameras_col[static_cast<std::size_t>(l)]];
      if (std::isnan(cams)) {
        points.cameras_used(row, l) = 0;
      } else {
        if (cams != std::floor(cams) || cams < 0 || cams > 255)
          throw DataError(table.where(r) + ": cameras of '" + points.landmarks[static_cast<std::size_t>(l)] + "' is " +
                          number_text(cams) + ", not a whole number 0..255");
        points.cameras_used(row, l) = static_cast<std::uint8_t>(cams);
      }
    }
  }
}

}  // namespace kinelab::io
