// Text parsing shared by every reader (parameters, YAML scalars, CSV, TUM, PCD, command lines):
// splitting, and strict numbers. A number is the whole string (no surrounding blanks), read in the
// C locale whatever the process locale is, in decimal (an optional sign, digits, fraction,
// exponent; "nan" and "inf" only where asked for), and range-checked before it is narrowed.
// Errors carry the place the text came from: "FILE:LINE: FIELD: expected WHAT, got 'TEXT'".
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace dynobs::text {

/// A text that is not what it should be; what() names the place and what was expected.
struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `s` without leading and trailing blanks (space, tab, CR, LF).
inline std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t b = 0, e = s.size();
  while (b < e && blank(s[b])) ++b;
  while (e > b && blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

/// Every field between separators, trimmed: "a, b,,c" -> {"a", "b", "", "c"}; "" -> {""}.
inline std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = s.find(sep, start);
    out.emplace_back(trim(s.substr(start, at == std::string_view::npos ? s.npos : at - start)));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

/// The non-empty fields of a list: "a,,b," -> {"a", "b"} (for command-line lists).
inline std::vector<std::string> split_list(std::string_view s, char sep = ',') {
  std::vector<std::string> out;
  for (auto& f : split(s, sep))
    if (!f.empty()) out.push_back(std::move(f));
  return out;
}

/// The words of `s` between runs of blanks: "  a \t b " -> {"a", "b"}.
inline std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
    const std::size_t b = i;
    while (i < s.size() && !(s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
    if (i > b) out.emplace_back(s.substr(b, i - b));
  }
  return out;
}

/// True if `s` begins with `prefix`.
inline bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

namespace detail {
/// `s` without one leading '+' that a sign-less std::from_chars would refuse ("+1" -> "1").
inline std::string_view drop_plus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') return s.substr(1);
  return s;
}
}  // namespace detail

/// The number `s` spells, or nothing. Non-finite values ("nan", "inf") only if allow_nonfinite;
/// out-of-range magnitudes ("1e999") are refused.
inline std::optional<double> to_double(std::string_view s, bool allow_nonfinite = false) {
  s = detail::drop_plus(s);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  if (!allow_nonfinite && !std::isfinite(v)) return std::nullopt;
  return v;
}

/// The decimal integer `s` spells ("-12", "+7"; not "7.0"), if it fits in Int.
template <typename Int>
std::optional<Int> to_int(std::string_view s) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  s = detail::drop_plus(s);
  Int v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

/// `v` as Int if it is a whole number within Int's range (checked before the conversion).
template <typename Int>
std::optional<Int> to_whole(double v) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  // The bounds are exact doubles: min is a power of two (or 0) and max + 1 is one.
  constexpr double lo = static_cast<double>(std::numeric_limits<Int>::min());
  constexpr double hi = 2.0 * static_cast<double>(std::numeric_limits<Int>::max() / 2 + 1);
  if (!std::isfinite(v) || std::floor(v) != v || v < lo || !(v < hi)) return std::nullopt;
  return static_cast<Int>(v);
}

/// v in the shortest text that reads back as v (std::to_chars: locale-free), e.g. "1e+300", for
/// messages: std::to_string prints 1e300 as 301 digits and 1e-9 as "0.000000".
inline std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// "SOURCE:LINE" (LINE > 0) or "SOURCE", the start of every located message.
inline std::string location(std::string_view source, int line) {
  std::string out(source);
  if (line > 0) out += ":" + std::to_string(line);
  return out;
}

/// Throws ParseError("WHERE: expected WHAT, got 'TEXT'").
[[noreturn]] inline void fail(std::string_view where, std::string_view what, std::string_view got) {
  throw ParseError(std::string(where) + ": expected " + std::string(what) + ", got '" +
                   std::string(got) + "'");
}

}  // namespace dynobs::text
