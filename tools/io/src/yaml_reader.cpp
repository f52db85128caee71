#include "yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "dynobs/util/text.hpp"

namespace dynobs::io {

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  try {
    YAML::Node root = YAML::Load(in);
    if (!root.IsDefined() || root.IsNull()) throw ConfigError(path + ": file is empty");
    return root;
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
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

long YamlMap::integer(const std::string& key, long fallback) const {
  if (!has(key)) return fallback;
  const double v = number(key);
  if (std::floor(v) != v || std::fabs(v) > 9e15) fail(key, "expected an integer");
  return static_cast<long>(v);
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
void flatten_into(const YamlMap& m, const std::string& prefix,
                  std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& key : m.keys()) {
    YAML::Node n = m.node(key);
    if (n.IsMap()) {
      flatten_into(m.map(key), prefix + key + ".", out);
    } else if (n.IsScalar()) {
      out.emplace_back(prefix + key, n.Scalar());
    } else {
      m.fail(key, "expected a single value or a nested mapping");
    }
  }
}
}  // namespace

std::vector<std::pair<std::string, std::string>> flatten(const YamlMap& map) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten_into(map, "", out);
  return out;
}

}  // namespace dynobs::io
