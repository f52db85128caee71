// dynobs: one executable, git-style subcommands (see `dynobs --help`), parsed by CLI11.
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "command.hpp"
#include "git_revision.h"

int main(int argc, char** argv) {
  using dynobs::cli::Action;
  CLI::App top("LiDAR dynamic-obstacle perception bench (Xia, Song, Peng, Drones 2025).", "dynobs");
  dynobs::cli::describe(
      top, "usage: dynobs <command> [options]   (dynobs <command> --help for its options)",
      "LiDAR dynamic-obstacle perception bench (Xia, Song, Peng, Drones 2025).");
  // A repeated single-value option keeps its last value, as `--seed 1 --seed 2` always did.
  top.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::map<std::string, Action> actions;
  for (const auto* c : dynobs::cli::commands())
    actions[c->name] = c->setup(*top.add_subcommand(c->name, c->summary));

  top.add_flag("--version", "print the version and the git revision of the sources, and exit");
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "--version") {
    std::cout << "dynobs " << DYNOBS_VERSION << " (git " << DYNOBS_GIT_REVISION << ")\n";
    return 0;
  }
  if (args.empty() || (args[0] == "help" && args.size() == 1)) {
    std::cout << top.help();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "help") {  // dynobs help CMD: that command's --help
    if (!actions.count(args[1])) {
      std::cerr << "dynobs help: unknown command '" << args[1] << "' (see dynobs --help)\n";
      return 2;
    }
    std::cout << top.get_subcommand(args[1])->help();
    return 0;
  }
  if (args[0][0] != '-' && !actions.count(args[0])) {
    std::cerr << "dynobs: unknown command '" << args[0] << "' (see dynobs --help)\n";
    return 2;
  }
  const auto name = [&]() -> std::string {
    const auto subs = top.get_subcommands();
    return subs.empty() ? std::string() : subs.front()->get_name();
  };
  const auto hint = [&](const std::string& cmd) {
    return cmd.empty() ? "(see dynobs --help)" : "(see dynobs " + cmd + " --help)";
  };
  try {
    top.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      std::cout << top.help();  // the help of the subcommand that asked for it
      return 0;
    }
    const std::string cmd = name();
    std::cerr << (cmd.empty() ? "dynobs" : "dynobs " + cmd) << ": " << e.what() << "\n"
              << hint(cmd) << "\n";
    return 2;
  }
  const std::string cmd = name();
  if (cmd.empty()) {
    std::cout << top.help();
    return 2;
  }
  try {
    return actions.at(cmd)();
  } catch (const dynobs::cli::UsageError& e) {
    std::cerr << "dynobs " << cmd << ": " << e.what() << "\n" << hint(cmd) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dynobs " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
