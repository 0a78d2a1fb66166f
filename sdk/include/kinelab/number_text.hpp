#pragma once
/// \file
/// Numbers as text for logs, messages and files, without float noise: `fps 100`, not
/// `fps 100.000000`; `0.22`, not `0.22000000000000003`.
///
/// - number_text: the shortest text that reads back to the same double (std::to_chars).
///   For measured or declared values: fps, cut-off frequencies, positions, parameters.
/// - time_text: a time derived as t0_s + frame / fps carries the rounding of that sum in
///   its last bits; it is written with 15 significant digits (std::numeric_limits<double>
///   ::digits10, the most that every double keeps through decimal text), trailing zeros
///   dropped: 0.01 + 21 / 100.0 gives "0.22".
/// - fixed_text: a declared number of decimals ("1.250" for 1.25 and 3).

#include <charconv>
#include <cmath>
#include <string>

namespace kinelab {

/// The shortest text that reads back to `value` ("100", "59.94005994005994", "nan", "inf").
inline std::string number_text(double value) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, value).ptr;
  return std::string(buf, end);
}

/// A time in seconds with 15 significant digits, trailing zeros dropped ("0.22", "-2.14",
/// "0.0333333333333333").
inline std::string time_text(double seconds) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, seconds, std::chars_format::general, 15).ptr;
  return std::string(buf, end);
}

/// `value` with exactly `decimals` (0..17) digits after the point ("2.500" for 2.5 and 3).
inline std::string fixed_text(double value, int decimals) {
  char buf[352];  // the longest fixed text of a double (1.8e308 with 17 decimals)
  const auto end = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals).ptr;
  return std::string(buf, end);
}

}  // namespace kinelab
