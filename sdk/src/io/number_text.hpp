#pragma once
// Number formatting into a caller's character buffer, inline for the SDK's CSV writers
// (csv_writer.cpp's append_* wrap these; points3d_csv.cpp formats whole rows with them).
// Every put_* needs kNumberRoom free bytes at `p` (it may store, and later overwrite, up to
// that many) and returns the end of what it wrote.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace kinelab::io::detail {

/// Longest text of a put_*: the shortest form of a double ("-1.2345678901234567e-308"); a
/// whole number has at most 20 characters and a fixed-point one 18 (sign, 16 digits, point).
inline constexpr std::size_t kMaxNumberChars = 24;
/// Free bytes a put_* needs at its output pointer (the fixed-point writer stores its digits
/// 8 bytes at a time, past the end of what it keeps).
inline constexpr std::size_t kNumberRoom = 40;

/// The shortest decimal form that reads back to the same double (std::to_chars); "inf",
/// "-inf", "nan" for those.
inline char* put_shortest(char* p, double value) {
  return std::to_chars(p, p + kNumberRoom, value).ptr;  // never fails: 24 characters suffice
}

/// A time in seconds with 15 significant digits, trailing zeros dropped (kinelab::time_text:
/// a derived time's last bits are rounding noise of t0_s + frame / fps); nothing for NaN.
inline char* put_time(char* p, double seconds) {
  if (std::isnan(seconds)) return p;
  return std::to_chars(p, p + kNumberRoom, seconds, std::chars_format::general, 15).ptr;
}

/// `seconds` as put_time writes it, read back.
inline double time_as_written(double seconds) {
  char buf[kNumberRoom];
  char* end = put_time(buf, seconds);
  double back = seconds;
  std::from_chars(buf, end, back);
  return back;
}

/// The shortest form, or nothing for NaN (an empty CSV cell).
inline char* put_number(char* p, double value) { return std::isnan(value) ? p : put_shortest(p, value); }

/// A whole number.
inline char* put_integer(char* p, std::int64_t value) { return std::to_chars(p, p + kNumberRoom, value).ptr; }

/// The eight decimal digits of `n` < 10^8 (with leading zeros), one per byte, first digit in
/// the lowest byte, as numbers 0..9 (add 0x30 to each byte for the characters). SWAR: one
/// 64-bit word holds two 4-digit halves in 32-bit lanes, then four 2-digit quarters in 16-bit
/// lanes, then eight digits in bytes; a lane never carries into the next (see the bounds).
inline std::uint64_t decimal_digits8(std::uint32_t n) {
  const std::uint64_t halves = (n / 10000) | (static_cast<std::uint64_t>(n % 10000) << 32);
  // x / 100 = (x * 10486) >> 20 for x < 10000 (the error 2.3e-7·x stays below 1/100);
  // products < 1.05e8 < 2^32 stay in their lane.
  const std::uint64_t hundreds = ((halves * 10486) >> 20) & 0x0000007F0000007FULL;
  const std::uint64_t quarters = hundreds | ((halves - 100 * hundreds) << 16);
  // y / 10 = (y * 103) >> 10 for y < 100 (at most 9.96 for y = 99); products < 2^14.
  const std::uint64_t tens = ((quarters * 103) >> 10) & 0x000F000F000F000FULL;
  return tens | ((quarters - 10 * tens) << 8);
}

/// Stores the eight bytes of `word` at `p`, lowest byte first.
inline void store_bytes8(char* p, std::uint64_t word) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &word, 8);
  } else {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<char>(word >> (8 * i));
  }
}

inline constexpr std::uint64_t kAsciiZeros = 0x3030303030303030ULL;  // '0' in every byte

/// The digits of `v` < 10^16 without leading zeros (at least one digit). Stores 16 bytes.
inline char* put_digits(char* p, std::uint64_t v) {
  if (v < 10) {  // the usual integer part of a position in metres or a residual in px
    *p = static_cast<char>('0' + v);
    return p + 1;
  }
  const std::uint64_t high = v < 100000000 ? v : v / 100000000;
  const std::uint64_t digits = decimal_digits8(static_cast<std::uint32_t>(high));
  const int leading = std::countr_zero(digits) / 8;  // zeros before the first digit (high > 0)
  store_bytes8(p, (digits >> (8 * leading)) + kAsciiZeros);
  p += 8 - leading;
  if (v >= 100000000) {
    store_bytes8(p, decimal_digits8(static_cast<std::uint32_t>(v % 100000000)) + kAsciiZeros);
    p += 8;
  }
  return p;
}

/// The `Width` (1..16) last digits of `v` < 10^Width, leading zeros included. Stores 16 bytes.
template <int Width>
inline char* put_digits_fixed_width(char* p, std::uint64_t v) {
  if constexpr (Width <= 8) {
    store_bytes8(p, (decimal_digits8(static_cast<std::uint32_t>(v)) >> (8 * (8 - Width))) + kAsciiZeros);
  } else {
    const std::uint64_t high = v / 100000000;  // the first Width - 8 digits
    if constexpr (Width == 9) {
      *p = static_cast<char>('0' + high);
    } else {
      store_bytes8(p, (decimal_digits8(static_cast<std::uint32_t>(high)) >> (8 * (16 - Width))) + kAsciiZeros);
    }
    store_bytes8(p + (Width - 8), decimal_digits8(static_cast<std::uint32_t>(v % 100000000)) + kAsciiZeros);
  }
  return p + Width;
}

/// `units` / 10^Decimals written with the point (`units` < 2^53): constant divisors, so
/// multiplications instead of divisions.
template <int Decimals>
inline char* put_scaled(char* p, std::uint64_t units) {
  if constexpr (Decimals == 0) {
    return put_digits(p, units);
  } else {
    std::uint64_t scale = 1;
    for (int i = 0; i < Decimals; ++i) scale *= 10;
    p = put_digits(p, units / scale);
    *p++ = '.';
    return put_digits_fixed_width<Decimals>(p, units % scale);
  }
}

/// `value` rounded to `decimals` (0..15) digits after the point, as
/// std::round(value · 10^decimals) would give, then written with the point put in: "1.250000"
/// for 1.25 and 6; a value that rounds to zero has no sign. NaN writes nothing; when
/// |value| · 10^decimals ≥ 2^53 (integers no longer exact) the shortest form is written.
inline char* put_fixed(char* p, double value, int decimals) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  if (std::isnan(value)) return p;
  const double scaled = value * kPow10[decimals];
  if (!(std::fabs(scaled) < 9007199254740992.0)) return put_shortest(p, value);  // 2^53
  // std::round (half away from zero) without the library call: truncate, then step by one
  // when the dropped fraction (exact: |scaled| < 2^53) is at least a half.
  auto units = static_cast<std::int64_t>(scaled);
  const double dropped = scaled - static_cast<double>(units);
  units += (dropped >= 0.5) - (dropped <= -0.5);
  *p = '-';
  p += units < 0;
  const auto magnitude = static_cast<std::uint64_t>(units < 0 ? -units : units);
  switch (decimals) {
    case 0: return put_scaled<0>(p, magnitude);
    case 1: return put_scaled<1>(p, magnitude);
    case 2: return put_scaled<2>(p, magnitude);
    case 3: return put_scaled<3>(p, magnitude);
    case 4: return put_scaled<4>(p, magnitude);
    case 5: return put_scaled<5>(p, magnitude);
    case 6: return put_scaled<6>(p, magnitude);
    case 7: return put_scaled<7>(p, magnitude);
    case 8: return put_scaled<8>(p, magnitude);
    case 9: return put_scaled<9>(p, magnitude);
    case 10: return put_scaled<10>(p, magnitude);
    case 11: return put_scaled<11>(p, magnitude);
    case 12: return put_scaled<12>(p, magnitude);
    case 13: return put_scaled<13>(p, magnitude);
    case 14: return put_scaled<14>(p, magnitude);
    default: return put_scaled<15>(p, magnitude);
  }
}

}  // namespace kinelab::io::detail
