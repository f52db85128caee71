// Registry of dynobs subcommands. Each cmd_*.cpp registers one with a static Command object.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dynobs::cli {

/// A git-style subcommand: `dynobs NAME args...`. `run` returns the process exit code.
struct Command {
  Command(std::string name, std::string summary,
          std::function<int(const std::vector<std::string>&)> run);
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>&)> run;
};

/// All registered commands, sorted by name.
std::vector<const Command*> commands();

}  // namespace dynobs::cli
