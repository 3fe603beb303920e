// Number text shared by the sweep report's CSV, markdown and SVG writers.
// std::to_chars ignores the C locale, so a host that called setlocale() still gets
// '.' decimal points and the same bytes.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace glim::cook::sweep_text {

inline std::string chars(double v, std::chars_format format, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, format, precision);
  return std::string(buf, r.ptr);
}

// Shortest text that reads back to the same double; "" for NaN.
inline std::string exact(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// "2.500" -> "2.5", "1.000" -> "1", "3.10e-04" -> "3.1e-4": for people, not for parsing back.
inline std::string trimmed(const std::string& s) {
  const size_t e = s.find('e');
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    mantissa.erase(mantissa.find_last_not_of('0') + 1);
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  if (e == std::string::npos) return mantissa;
  return mantissa + "e" + std::to_string(std::atoi(s.c_str() + e + 1));
}

// Rounded to `digits` significant digits, trailing zeros dropped; fixed notation from
// 1e-3 up to 1e6, scientific outside.
inline std::string significant(double v, int digits) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) return "0";
  const std::string sci = chars(v, std::chars_format::scientific, digits - 1);
  const int exponent = std::atoi(sci.c_str() + sci.find('e') + 1);  // of the rounded value: 9.996 -> 1.00e+01
  if (exponent < -3 || exponent >= 6) return trimmed(sci);
  return trimmed(chars(v, std::chars_format::fixed, std::max(0, digits - 1 - exponent)));
}

inline std::string fixed2(double v) { return chars(v, std::chars_format::fixed, 2); }

}  // namespace glim::cook::sweep_text
