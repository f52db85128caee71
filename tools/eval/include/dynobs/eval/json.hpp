// A tiny deterministic JSON writer: objects keep insertion order, numbers print with a fixed
// number of decimals, non-finite numbers print as null, strings are escaped.
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dynobs::eval {

/// A JSON value to be written (no parsing).
class Json {
 public:
  enum class Kind { Null, Bool, Int, Number, String, Array, Object };

  /// null.
  Json() = default;
  /// true / false.
  Json(bool b) : kind_(Kind::Bool), int_(b ? 1 : 0) {}
  /// An integer.
  template <typename T,
            typename = std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>>
  Json(T i) : kind_(Kind::Int), int_(static_cast<long long>(i)) {}
  /// A number printed with `digits` decimals (null if not finite).
  Json(double v, int digits = 6) : kind_(Kind::Number), num_(v), digits_(digits) {}
  /// A string.
  Json(const char* s) : kind_(Kind::String), str_(s) {}
  /// A string.
  Json(std::string s) : kind_(Kind::String), str_(std::move(s)) {}

  /// An empty array.
  static Json array();
  /// An empty object.
  static Json object();

  /// Appends to an array; returns *this.
  Json& push(Json v);
  /// Sets `key` of an object (a new key goes last, an existing one keeps its place).
  Json& set(const std::string& key, Json v);
  /// The kind of value.
  Kind kind() const { return kind_; }

  /// The text, pretty-printed with `indent` spaces per level (0: one line).
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int level) const;
  Kind kind_ = Kind::Null;
  long long int_ = 0;
  double num_ = 0;
  int digits_ = 6;
  std::string str_;
  std::vector<Json> items_;
  std::vector<std::string> keys_;
};

/// `s` as a quoted, escaped JSON string.
std::string json_quote(const std::string& s);

}  // namespace dynobs::eval
