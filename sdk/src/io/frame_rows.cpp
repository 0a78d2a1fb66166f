#include "kinelab/io/frame_rows.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "kinelab/error.hpp"

namespace kinelab::io {
namespace {

std::string frame_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

FrameRows frame_rows(const CsvTable& table, std::size_t column) {
  const auto& names = table.names();
  const std::string name = column < names.size() ? "'" + names[column] + "'" : std::to_string(column + 1);
  if (table.rows == 0) throw DataError(table.source + ": no data rows after the header");
  FrameRows out;
  out.row_of.resize(table.rows);
  std::int64_t previous = 0;
  // 2^53: beyond it a double no longer holds every whole number.
  constexpr double kMaxFrame = 9007199254740992.0;
  const auto values = table.values();  // one span for the loop (at() is for a few cells)
  for (std::size_t r = 0; r < table.rows; ++r) {
    const double v = values[r * table.columns + column];
    if (std::isnan(v)) throw DataError(table.where(r) + ": the frame column " + name + " is empty");
    if (v != std::floor(v) || std::fabs(v) > kMaxFrame)
      throw DataError(table.where(r) + ": frame number " + frame_text(v) + " in column " + name +
                      " is not a whole number");
    const auto frame = static_cast<std::int64_t>(v);
    if (r == 0) {
      out.first_frame = frame;
    } else if (frame <= previous) {
      throw DataError(table.where(r) + ": frame " + std::to_string(frame) + " follows frame " +
                      std::to_string(previous) + "; frame numbers must increase from row to row");
    }
    out.row_of[r] = frame - out.first_frame;
    previous = frame;
  }
  out.frames = previous - out.first_frame + 1;
  const auto limit = static_cast<std::int64_t>(table.rows) * 10 + 100000;
  if (out.frames > limit) {
    // Name the largest jump: that is where the typo is.
    std::size_t worst = 1;
    for (std::size_t r = 2; r < table.rows; ++r)
      if (out.row_of[r] - out.row_of[r - 1] > out.row_of[worst] - out.row_of[worst - 1]) worst = r;
    throw DataError(table.where(worst) + ": frame numbers jump from " +
                    std::to_string(out.first_frame + out.row_of[worst - 1]) + " to " +
                    std::to_string(out.first_frame + out.row_of[worst]) + "; " + std::to_string(out.frames) +
                    " frames for " + std::to_string(table.rows) + " rows is too many (check that frame number)");
  }
  return out;
}

}  // namespace kinelab::io
