#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace dynobs::cli {

Args& Args::option(const std::string& name) {
  known_[name] = true;
  return *this;
}

Args& Args::flag(const std::string& name) {
  known_[name] = false;
  return *this;
}

bool Args::parse(const std::vector<std::string>& argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage_;
      return false;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2);
      std::optional<std::string> value;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      auto it = known_.find(name);
      if (it == known_.end()) throw UsageError("unknown option --" + name);
      if (it->second) {
        if (!value) {
          if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
          value = argv[++i];
        }
        values_[name].push_back(*value);
      } else {
        if (value) throw UsageError("option --" + name + " takes no value");
        values_[name].push_back("1");
      }
    } else {
      positionals_.push_back(a);
    }
  }
  return true;
}

bool Args::has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> Args::all(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::get_double(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string s = get(name);
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw UsageError("option --" + name + " expects a number, got '" + s + "'");
  return v;
}

long Args::get_int(const std::string& name, long fallback) const {
  if (!has(name)) return fallback;
  const std::string s = get(name);
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0)
    throw UsageError("option --" + name + " expects an integer, got '" + s + "'");
  return v;
}

std::vector<std::pair<std::string, std::string>> Args::key_values(const std::string& name) const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : all(name)) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--" + name + " " + kv + ": expected key=value");
    out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return out;
}

const std::string& Args::positional(std::size_t i, const std::string& what) const {
  if (i >= positionals_.size()) throw UsageError("missing " + what);
  return positionals_[i];
}

}  // namespace dynobs::cli
