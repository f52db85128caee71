// dynobs: one executable, git-style subcommands (see `dynobs --help`).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "args.hpp"
#include "command.hpp"

namespace dynobs::cli {

namespace {
std::vector<const Command*>& registry() {
  static std::vector<const Command*> r;
  return r;
}
}  // namespace

Command::Command(std::string n, std::string s,
                 std::function<int(const std::vector<std::string>&)> r)
    : name(std::move(n)), summary(std::move(s)), run(std::move(r)) {
  registry().push_back(this);
}

std::vector<const Command*> commands() {
  auto r = registry();
  std::sort(r.begin(), r.end(),
            [](const Command* a, const Command* b) { return a->name < b->name; });
  return r;
}

}  // namespace dynobs::cli

namespace {
void print_help() {
  std::cout << "usage: dynobs <command> [options]   (dynobs <command> --help for its options)\n\n"
               "LiDAR dynamic-obstacle perception bench (Xia, Song, Peng, Drones 2025).\n\n"
               "commands:\n";
  for (const auto* c : dynobs::cli::commands()) {
    std::string pad(c->name.size() < 14 ? 14 - c->name.size() : 1, ' ');
    std::cout << "  " << c->name << pad << c->summary << "\n";
  }
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help();
    return args.empty() ? 2 : 0;
  }
  for (const auto* c : dynobs::cli::commands()) {
    if (c->name != args[0]) continue;
    try {
      return c->run(std::vector<std::string>(args.begin() + 1, args.end()));
    } catch (const dynobs::cli::UsageError& e) {
      std::cerr << "dynobs " << c->name << ": " << e.what() << "\n(see dynobs " << c->name
                << " --help)\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "dynobs " << c->name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "dynobs: unknown command '" << args[0] << "' (see dynobs --help)\n";
  return 2;
}
