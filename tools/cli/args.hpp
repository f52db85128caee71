// A small command-line parser: `--key value`, `--key=value`, `--flag`, and positionals.
// Unknown options are an error naming the option; `--help` is reported to the caller.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dynobs::cli {

/// Thrown for bad command lines; main prints it with the usage hint.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Declares options, then parses. Values are strings; typed getters validate them.
class Args {
 public:
  /// `usage` is printed by --help: the synopsis line(s) and option descriptions.
  explicit Args(std::string usage) : usage_(std::move(usage)) {}
  /// An option that takes a value (`--name VALUE`); repeated options keep every value.
  Args& option(const std::string& name);
  /// An option without a value (`--name`).
  Args& flag(const std::string& name);
  /// Parses; returns false if --help was given (usage already printed to stdout).
  bool parse(const std::vector<std::string>& argv);

  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> all(const std::string& name) const;
  double get_double(const std::string& name, double fallback) const;
  long get_int(const std::string& name, long fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// Every value of a repeatable `--name key=value` option, split at the first '='.
  std::vector<std::pair<std::string, std::string>> key_values(const std::string& name) const;
  /// The i-th positional or a UsageError naming `what`.
  const std::string& positional(std::size_t i, const std::string& what) const;
  const std::string& usage() const { return usage_; }

 private:
  std::string usage_;
  std::map<std::string, bool> known_;  // name -> takes a value
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positionals_;
};

}  // namespace dynobs::cli
