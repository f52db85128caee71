#include "command.hpp"

#include <algorithm>
#include <sstream>

#include "dynobs/util/text.hpp"

namespace dynobs::cli {

namespace {

std::vector<const Command*>& registry() {
  static std::vector<const Command*> r;
  return r;
}

/// CLI11's help with our synopsis line and description first (CLI11's "Usage:" line names no
/// flags, and an app's own description is the one-line summary in the list of commands).
class Help : public CLI::Formatter {
 public:
  Help(std::string synopsis, std::string description)
      : synopsis_(std::move(synopsis)), description_(std::move(description)) {
    while (!description_.empty() && description_.back() == '\n') description_.pop_back();
  }
  std::string make_usage(const CLI::App*, std::string) const override { return synopsis_ + "\n"; }
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::stringstream out;
    out << make_usage(app, name) << "\n"
        << description_ << "\n"
        << make_positionals(app) << make_groups(app, mode) << make_subcommands(app, mode) << '\n'
        << make_footer(app);
    return out.str();
  }

 private:
  std::string synopsis_, description_;
};

}  // namespace

Command::Command(std::string n, std::string s, std::function<Action(CLI::App&)> set)
    : name(std::move(n)), summary(std::move(s)), setup(std::move(set)) {
  registry().push_back(this);
}

std::vector<const Command*> commands() {
  auto r = registry();
  std::sort(r.begin(), r.end(),
            [](const Command* a, const Command* b) { return a->name < b->name; });
  return r;
}

void describe(CLI::App& app, const std::string& synopsis, const std::string& description) {
  auto help = std::make_shared<Help>(synopsis, description);
  help->column_width(24);
  app.formatter(help);
}

CLI::Validator unnamed(CLI::Validator check) {
  check.description("");
  return check;
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& s) {
        const auto v = text::to_double(s);
        return v && *v > 0 ? std::string() : "expected a number > 0, got '" + s + "'";
      },
      "");
}

CLI::Option* repeatable(CLI::Option* option) {
  return option->allow_extra_args(false);
}

std::vector<std::pair<std::string, std::string>> key_values(const std::vector<std::string>& texts,
                                                            const std::string& flag) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : texts) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--" + flag + " " + kv + ": expected key=value");
    out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return out;
}

std::pair<int, int> seed_range(const std::string& s) {
  const auto dots = s.find("..");
  const auto a = text::to_int<int>(s.substr(0, dots));
  const auto b = dots == std::string::npos ? a : text::to_int<int>(s.substr(dots + 2));
  if (!a || !b || *a < 0)
    throw UsageError("--seeds " + s + ": expected A..B (e.g. 1..5) or a single seed");
  if (*b < *a) throw UsageError("--seeds " + s + ": expected A..B with A <= B");
  return {*a, *b};
}

void add_scenario_flags(CLI::App& app, ScenarioFlags& f) {
  app.add_option("SCENARIO", f.scenario, "a scenario YAML file, or a name from scenarios/")
      ->required()
      ->type_name("");
  app.add_option("--seed", f.seed, "override the scenario's seed")->type_name("N");
  app.add_option("--duration", f.duration, "override the simulated duration (s)")->type_name("S");
  repeatable(app.add_option("--set", f.sets,
                            "override a scenario value (sensor.<field>, drone.speed, "
                            "perception.<param>, ...); repeatable")
                 ->type_name("key=value"));
}

}  // namespace dynobs::cli
