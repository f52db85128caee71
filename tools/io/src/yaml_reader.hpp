// Strict YAML reading for scenario and parameter files: every error names the file, the line and
// the key, and a key nobody asked for is an error (so a typo never silently falls back to a
// default). Internal to dynobs_io: YAML types stay out of its public headers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "dynobs/io/config_error.hpp"

namespace dynobs::io {

/// The largest configuration file read (scenario, parameters, meta.yaml): 16 MiB.
constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;

/// Parses YAML text strictly: a syntax error, a duplicate key, an anchor or alias, a key that is
/// not text, a second document or more than kMaxYamlBytes is a ConfigError("SOURCE:LINE: ...").
/// An empty text gives a null node.
YAML::Node parse_yaml(const std::string& text, const std::string& source);

/// The bytes of a configuration file, refused above kMaxYamlBytes before they are read.
std::string read_yaml_text(const std::string& path);

/// Loads a YAML file through parse_yaml(); a missing or empty file is a ConfigError too.
YAML::Node load_yaml_file(const std::string& path);

/// One YAML mapping, read key by key. `finish()` rejects the keys that were never read.
class YamlMap {
 public:
  /// `path` names the mapping in messages, e.g. "actors[2].motion".
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  /// A number that must lie in [lo, hi] (inclusive) — "impossible values" are errors.
  double number_in(const std::string& key, double fallback, double lo, double hi) const;
  /// A whole number in [lo, hi] ("12", "1e3"; not "1.5"), checked before it is narrowed.
  long integer(const std::string& key, long fallback, long lo, long hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// The text of a single value (a number, word or quoted text), for parsers of their own.
  std::string scalar(const std::string& key) const;
  /// A flow sequence of numbers of the given length (0 = any length).
  std::vector<double> numbers(const std::string& key, std::size_t length = 0) const;
  /// A sequence of number sequences, each of `width` numbers (0 = any): e.g. waypoints.
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t width) const;
  /// A nested mapping.
  YamlMap map(const std::string& key) const;
  /// The raw node (marked as read).
  YAML::Node node(const std::string& key) const;
  /// Every key of this mapping, in file order (all of them then count as read).
  std::vector<std::string> keys() const;
  /// Throws for the first key that no getter asked for, listing the ones that are known.
  void finish() const;

  /// "FILE:LINE: " for a node of this file.
  std::string where(const YAML::Node& node) const;
  /// Error for key `key`: "FILE:LINE: PATH.KEY: MESSAGE".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node get(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> read_;
};

/// One scalar of a flattened mapping.
struct FlatValue {
  std::string key;    ///< dotted path below the mapping, e.g. "dbscan.eps"
  std::string value;  ///< the scalar's text
  std::string where;  ///< "FILE:LINE: PATH.KEY" of the value, the start of any message about it
};

/// Every scalar of a (nested) mapping, in file order (nested maps use dots). A key reached twice
/// (`a.b: 1` beside `a: {b: 2}`) is a ConfigError naming both lines.
std::vector<FlatValue> flatten(const YamlMap& map);

}  // namespace dynobs::io
