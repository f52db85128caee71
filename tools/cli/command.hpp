// The dynobs subcommands: each cmd_*.cpp declares its flags on a CLI11 subcommand and returns the
// action that runs it, one app call. Registered by a static Command object.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dynobs::cli {

/// A bad command line found after parsing (exit code 2, printed with the --help hint).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a command runs once its flags are parsed; returns the process exit code.
using Action = std::function<int()>;

/// A git-style subcommand: `dynobs NAME args...`.
struct Command {
  /// Registers the command; `setup` declares its flags on the subcommand and returns its action.
  Command(std::string name, std::string summary, std::function<Action(CLI::App&)> setup);
  std::string name;                        ///< `dynobs NAME`
  std::string summary;                     ///< one line in `dynobs --help`
  std::function<Action(CLI::App&)> setup;  ///< declares the flags, returns the action
};

/// All registered commands, sorted by name.
std::vector<const Command*> commands();

/// Lays out --help of `app` as SYNOPSIS, a blank line, DESCRIPTION, then CLI11's lists of
/// positionals, options and subcommands.
void describe(CLI::App& app, const std::string& synopsis, const std::string& description);

/// `check` without its name in --help ("N" rather than "N:INT in [0 - 256]"; the text says it).
CLI::Validator unnamed(CLI::Validator check);

/// Accepts a number > 0 ("--speed: expected a number > 0, got '0'").
CLI::Validator positive();

/// Makes a vector option take one value per occurrence (`--set a=1 --set b=2`), so that it never
/// swallows the positionals after it.
CLI::Option* repeatable(CLI::Option* option);

/// "key=value" texts as pairs; UsageError("--FLAG TEXT: expected key=value") otherwise.
std::vector<std::pair<std::string, std::string>> key_values(const std::vector<std::string>& texts,
                                                            const std::string& flag);

/// `--seeds A..B` (seeds A to B) or `--seeds S` (the one seed S), with 0 <= A <= B, the meaning
/// --seeds has in every command; UsageError naming the flag otherwise.
std::pair<int, int> seed_range(const std::string& text);

/// The flags every scenario command shares.
struct ScenarioFlags {
  std::string scenario;           ///< SCENARIO: a file, or a name (see README "Scenarios")
  std::string seed, duration;     ///< --seed N, --duration S ("": the scenario's)
  std::vector<std::string> sets;  ///< --set key=value, in order
};

/// Declares SCENARIO, --seed, --duration and --set on `app`.
void add_scenario_flags(CLI::App& app, ScenarioFlags& flags);

}  // namespace dynobs::cli
