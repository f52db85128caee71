#include "yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

/// "FILE:LINE: " of a mark.
std::string at(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + (mark.is_null() ? std::string("?") : std::to_string(mark.line + 1)) + ": ";
}

/// Walks the parser's events and refuses what yaml-cpp would take silently: a key repeated in
/// one mapping (its node lookup keeps the first), anchors and aliases (shared nodes: a few lines
/// that expand exponentially when read), and keys that are not plain text.
class StrictEvents : public YAML::EventHandler {
 public:
  explicit StrictEvents(std::string source) : source_(std::move(source)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark, anchor, nullptr);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { refuse_alias(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    stack_.push_back(Container{false, {}, true, 0, node(mark, anchor, nullptr)});
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    stack_.push_back(Container{true, {}, true, 0, node(mark, anchor, nullptr)});
  }
  void OnMapEnd() override { stack_.pop_back(); }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override { refuse_alias(mark); }

 private:
  struct Container {
    bool map;
    std::map<std::string, int> keys;  ///< maps: key -> line
    bool expect_key;                  ///< maps: the next node is a key
    int items;                        ///< sequences: items so far
    std::string path;                 ///< where this container is, e.g. "actors[1].motion"
  };

  [[noreturn]] void refuse_alias(const YAML::Mark& mark) const {
    throw ConfigError(at(source_, mark) +
                      "YAML anchors and aliases (&name, *name, <<: *name) are not supported: "
                      "write the values out");
  }

  /// One node (a scalar if `value` is set) in the innermost container; returns its path.
  std::string node(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
    if (anchor != YAML::NullAnchor) refuse_alias(mark);
    if (stack_.empty()) return "";
    Container& c = stack_.back();
    if (!c.map) return c.path + "[" + std::to_string(c.items++) + "]";
    const bool is_key = c.expect_key;
    c.expect_key = !c.expect_key;
    if (!is_key) return key_path_;
    if (!value)
      throw ConfigError(at(source_, mark) + (c.path.empty() ? "top level" : c.path) +
                        ": expected a plain key (text), not a list, a mapping or nothing");
    key_path_ = c.path.empty() ? *value : c.path + "." + *value;
    const int line = mark.is_null() ? 0 : mark.line + 1;
    const auto [it, fresh] = c.keys.emplace(*value, line);
    if (!fresh)
      throw ConfigError(at(source_, mark) + key_path_ + ": duplicate key (first on line " +
                        std::to_string(it->second) + ")");
    return key_path_;
  }

  std::string source_;
  std::vector<Container> stack_;
  std::string key_path_;  ///< the path of the last key read
};

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  if (text.size() > kMaxYamlBytes)
    throw ConfigError(source + ": file of " + std::to_string(text.size()) +
                      " bytes is larger than the limit for a configuration file (" +
                      std::to_string(kMaxYamlBytes) + " bytes)");
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StrictEvents events(source);
      if (parser.HandleNextDocument(events) && parser.HandleNextDocument(events))
        throw ConfigError(source + ": more than one YAML document (a second '---')");
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(at(source, e.mark) + "YAML syntax error: " + e.msg);
  }
}

std::string read_yaml_text(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxYamlBytes)
    throw ConfigError(path + ": file of " + std::to_string(size) +
                      " bytes is larger than the limit for a configuration file (" +
                      std::to_string(kMaxYamlBytes) + " bytes)");
  try {
    return util::read_file(path);
  } catch (const std::exception&) {
    throw ConfigError(path + ": cannot open file");
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  YAML::Node root = parse_yaml(read_yaml_text(path), path);
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(path + ": file is empty");
  return root;
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap())
    throw ConfigError(where(node_) + (path_.empty() ? "top level" : path_) +
                      ": expected a mapping of key: value");
}

std::string YamlMap::where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  return file_ + ":" + (m.is_null() ? std::string("?") : std::to_string(m.line + 1)) + ": ";
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  YAML::Node n = node_[key];
  const std::string name = path_.empty() ? key : path_ + "." + key;
  throw ConfigError(where(n.IsDefined() ? n : node_) + name + ": " + message);
}

bool YamlMap::has(const std::string& key) const {
  read_.insert(key);
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::get(const std::string& key) const {
  read_.insert(key);
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing (required)");
  return n;
}

static bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const auto v = text::to_double(n.Scalar());
  if (v) out = *v;
  return v.has_value();
}

double YamlMap::number(const std::string& key) const {
  YAML::Node n = get(key);
  double v = 0;
  if (!parse_double(n, v))
    fail(key, "expected a number, got '" +
                  (n.IsScalar() ? n.Scalar()
                                : std::string("a ") + (n.IsSequence() ? "list" : "mapping")) +
                  "'");
  return v;
}

double YamlMap::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlMap::number_in(const std::string& key, double fallback, double lo, double hi) const {
  const double v = number(key, fallback);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "value " << v << " is out of range [" << lo << ", " << hi << "]";
    fail(key, os.str());
  }
  return v;
}

long YamlMap::integer(const std::string& key, long fallback, long lo, long hi) const {
  if (!has(key)) return fallback;
  const double v = number(key);
  const auto whole = text::to_whole<long>(v);
  if (!whole || *whole < lo || *whole > hi)
    fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got '" + scalar(key) + "'");
  return *whole;
}

bool YamlMap::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  YAML::Node n = get(key);
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "yes" || s == "on" || s == "1") return true;
  if (s == "false" || s == "no" || s == "off" || s == "0") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlMap::string(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a text value");
  return n.Scalar();
}

std::string YamlMap::scalar(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a single value, not a list or mapping");
  return n.Scalar();
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t length) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers like [1, 2]");
  std::vector<double> out;
  for (const auto& item : n) {
    double v = 0;
    if (!parse_double(item, v))
      fail(key, "expected a list of numbers, found '" +
                    (item.IsScalar() ? item.Scalar() : std::string("a nested value")) + "'");
    out.push_back(v);
  }
  if (length != 0 && out.size() != length)
    fail(key, "expected " + std::to_string(length) + " numbers, got " + std::to_string(out.size()));
  return out;
}

std::vector<std::vector<double>> YamlMap::rows(const std::string& key, std::size_t width) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of points like [[x, y], [x, y]]");
  std::vector<std::vector<double>> out;
  for (const auto& row : n) {
    if (!row.IsSequence()) fail(key, "expected each entry to be a list of numbers like [x, y]");
    std::vector<double> r;
    for (const auto& item : row) {
      double v = 0;
      if (!parse_double(item, v))
        fail(key, "expected numbers, found '" +
                      (item.IsScalar() ? item.Scalar() : std::string("a nested value")) + "'");
      r.push_back(v);
    }
    if (width != 0 && r.size() != width)
      fail(key, "expected entries of " + std::to_string(width) + " numbers, got one of " +
                    std::to_string(r.size()));
    out.push_back(std::move(r));
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "expected a mapping of key: value");
  return YamlMap(n, file_, path_.empty() ? key : path_ + "." + key);
}

YAML::Node YamlMap::node(const std::string& key) const {
  return get(key);
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    out.push_back(kv.first.Scalar());
    read_.insert(out.back());
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (read_.count(key)) continue;
    std::string known;
    for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
    const std::string name = path_.empty() ? key : path_ + "." + key;
    throw ConfigError(where(kv.first) + "unknown key '" + name + "'" +
                      (known.empty() ? std::string() : " (known keys here: " + known + ")"));
  }
}

namespace {
void flatten_into(const YamlMap& m, const std::string& prefix, std::vector<FlatValue>& out,
                  std::map<std::string, std::string>& seen) {
  for (const auto& key : m.keys()) {
    YAML::Node n = m.node(key);
    const std::string name = m.path().empty() ? key : m.path() + "." + key;
    if (n.IsMap()) {
      flatten_into(m.map(key), prefix + key + ".", out, seen);
    } else if (n.IsScalar()) {
      const std::string where = m.where(n) + name;
      const auto [it, fresh] = seen.emplace(prefix + key, where);
      if (!fresh) throw ConfigError(where + ": duplicate key (also set at " + it->second + ")");
      out.push_back(FlatValue{prefix + key, n.Scalar(), where});
    } else {
      m.fail(key, "expected a single value or a nested mapping");
    }
  }
}
}  // namespace

std::vector<FlatValue> flatten(const YamlMap& map) {
  std::vector<FlatValue> out;
  std::map<std::string, std::string> seen;
  flatten_into(map, "", out, seen);
  return out;
}

}  // namespace dynobs::io
