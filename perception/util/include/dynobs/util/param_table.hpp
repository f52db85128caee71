// Dotted "key = value" parameters: one table per configuration object, each key bound to one
// typed field with its admissible values. Perception parameters, sensor fields and scenario keys
// are all set, listed and checked through such a table, so text is parsed in one place (text.hpp)
// and a value is refused with the same kind of message everywhere.
//
//   PipelineConfig c;
//   ParamTable t;
//   t.real("dbscan.eps", c.dbscan.eps, Range{1e-3, 100.0}, "a real number in [0.001, 100]");
//   t.set("dbscan.eps", "0.4");  // c.dbscan.eps == 0.4; a bad text throws ParamError
#pragma once

#include <charconv>
#include <cstdint>
#include <functional>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "dynobs/util/text.hpp"

namespace dynobs::params {

/// The admissible numbers of a key: [lo, hi], or (lo, hi] when lo_open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;

  /// True if `v` lies in the range (never for NaN).
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  /// "[lo, hi]" or "(lo, hi]", the bounds printed as std::ostream does (6 significant digits).
  std::string text() const {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    return os.str();
  }
};

/// A refused key or value. what() is the table's wording; the parts are kept for callers that
/// word it their own way (e.g. "FILE:LINE: key: ...").
struct ParamError : std::invalid_argument {
  enum class Kind { UnknownKey, BadValue };
  /// `message` is the full text of what().
  ParamError(Kind k, std::string key_, std::string value_, std::string expected_,
             const std::string& message)
      : std::invalid_argument(message),
        kind(k),
        key(std::move(key_)),
        value(std::move(value_)),
        expected(std::move(expected_)) {}
  Kind kind;
  std::string key, value;
  std::string expected;  ///< BadValue: what a valid value looks like; UnknownKey: the known keys
};

/// One key, bound to a field of one configuration object.
struct Param {
  std::string key;
  std::string expected;  ///< what a valid text looks like, e.g. "a real number in [0, 1]"
  bool numeric = false;  ///< a real or integer key (number() and range apply)
  Range range;           ///< numeric keys: the admissible values
  /// Sets the field from `text`; returns "" or, if refused (field unchanged), what was expected.
  std::function<std::string(std::string_view text)> parse;
  /// The field's value as text; parse(show()) sets the same value again.
  std::function<std::string()> show;
  /// Numeric keys: the field's value.
  std::function<double()> number;
};

/// A real number as the shortest text that reads back as the same double ("0.1", "1e-05").
inline std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// How a table words refusals and shows reals.
struct Wording {
  /// Message for a refused value of a known key.
  std::function<std::string(const std::string& key, const std::string& value,
                            const std::string& expected)>
      bad_value =
          [](const std::string& key, const std::string& value, const std::string& expected) {
            return "parameter '" + key + "': bad value '" + value + "' (expected " + expected + ")";
          };
  /// Message for an unknown key, given every known key.
  std::function<std::string(const std::string& key, const std::vector<std::string>& keys)>
      unknown_key = [](const std::string& key, const std::vector<std::string>& keys) {
        std::string msg = "unknown parameter '" + key + "' (expected one of:";
        for (const auto& k : keys) msg += " " + k;
        return msg + ")";
      };
  /// Text of a real value in show().
  std::function<std::string(double)> real = shortest;
  /// What a real key expects when the text is no number at all ("": the key's own expectation).
  std::string not_a_number;
  /// What an integer key expects when the text is no whole number ("": the key's own).
  std::string not_an_integer;
};

/// The keys of one configuration object, in the order they were added.
class ParamTable {
 public:
  /// An empty table that words its errors with `wording`.
  explicit ParamTable(Wording wording = {}) : wording_(std::move(wording)) {}

  /// A real field; values outside `range` are refused.
  ParamTable& real(std::string key, double& field, Range range, std::string expected) {
    Param p = numeric(std::move(key), std::move(expected), range);
    p.parse = [&field, range, want = p.expected, nan = wording_.not_a_number](std::string_view s) {
      const auto v = text::to_double(s);
      if (!v) return nan.empty() ? want : nan;
      if (!range.contains(*v)) return want;
      field = *v;
      return std::string();
    };
    p.show = [&field, f = wording_.real] { return f(field); };
    p.number = [&field] { return field; };
    return add(std::move(p));
  }

  /// An integer field of any integer type: the text is a whole number ("12", "1e3") in `range`
  /// that fits the type.
  template <typename Int>
  ParamTable& integer(std::string key, Int& field, Range range, std::string expected) {
    Param p = numeric(std::move(key), std::move(expected), range);
    p.parse = [&field, range, want = p.expected,
               nan = wording_.not_an_integer](std::string_view s) {
      const auto v = text::to_double(s);
      const auto w = v ? text::to_whole<Int>(*v) : std::nullopt;
      if (!w) return nan.empty() ? want : nan;
      if (!range.contains(*v)) return want;
      field = *w;
      return std::string();
    };
    p.show = [&field] { return std::to_string(field); };
    p.number = [&field] { return static_cast<double>(field); };
    return add(std::move(p));
  }

  /// A boolean field written true|false (or 1|0).
  ParamTable& boolean(std::string key, bool& field, std::string expected = "true|false") {
    Param p{std::move(key), std::move(expected), false, Range{}, {}, {}, {}};
    p.parse = [&field, want = p.expected](std::string_view s) {
      if (s == "true" || s == "1") {
        field = true;
      } else if (s == "false" || s == "0") {
        field = false;
      } else {
        return want;
      }
      return std::string();
    };
    p.show = [&field] { return std::string(field ? "true" : "false"); };
    return add(std::move(p));
  }

  /// A field holding one of a few named values (e.g. an enum).
  template <typename T>
  ParamTable& choice(std::string key, T& field, std::vector<std::pair<std::string, T>> names,
                     std::string expected) {
    Param p{std::move(key), std::move(expected), false, Range{}, {}, {}, {}};
    p.parse = [&field, names, want = p.expected](std::string_view s) {
      for (const auto& [name, value] : names) {
        if (s == name) {
          field = value;
          return std::string();
        }
      }
      return want;
    };
    p.show = [&field, names] {
      for (const auto& [name, value] : names)
        if (field == value) return name;
      return std::string("?");
    };
    return add(std::move(p));
  }

  /// A key with its own parse/show (e.g. one whose limits depend on another field).
  ParamTable& add(Param p) {
    params_.push_back(std::move(p));
    return *this;
  }

  /// Sets `key` from `value`; throws ParamError (unknown key, or bad value: field unchanged).
  void set(const std::string& key, std::string_view value) const {
    const Param* p = find(key);
    if (!p) {
      const auto known = keys();
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw ParamError(ParamError::Kind::UnknownKey, key, std::string(value), list,
                       wording_.unknown_key(key, known));
    }
    const std::string want = p->parse(value);
    if (!want.empty())
      throw ParamError(ParamError::Kind::BadValue, key, std::string(value), want,
                       wording_.bad_value(key, std::string(value), want));
  }

  /// The key called `key`, or nullptr.
  const Param* find(const std::string& key) const {
    for (const Param& p : params_)
      if (p.key == key) return &p;
    return nullptr;
  }
  /// Every key, in table order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const Param& p : params_) out.push_back(p.key);
    return out;
  }
  /// Every key with its value as text, in table order.
  std::vector<std::pair<std::string, std::string>> values() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Param& p : params_) out.emplace_back(p.key, p.show());
    return out;
  }
  /// The first numeric key whose value lies outside its range, or nullptr.
  const Param* first_out_of_range() const {
    for (const Param& p : params_)
      if (p.numeric && !p.range.contains(p.number())) return &p;
    return nullptr;
  }

 private:
  static Param numeric(std::string key, std::string expected, Range range) {
    return Param{std::move(key), std::move(expected), true, range, {}, {}, {}};
  }
  Wording wording_;
  std::vector<Param> params_;
};

}  // namespace dynobs::params
