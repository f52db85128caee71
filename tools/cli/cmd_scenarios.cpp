// dynobs scenarios: the scenario names SCENARIO takes, where each comes from, and what it is.
#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "dynobs/app/data_files.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app, "usage: dynobs scenarios [--paths]",
           "Lists the scenarios a name finds (SCENARIO of sim, run, render, view, sweep): "
           "$DYNOBS_SCENARIO_PATH's\ndirectories first, then the ones installed with the "
           "binary (PREFIX/share/dynobs/scenarios).\n");
  auto paths = std::make_shared<bool>(false);
  app.add_flag("--paths", *paths, "print each scenario's file instead of its description");
  return [paths] {
    const auto list = app::list_scenarios();
    if (list.empty()) {
      std::cerr << "dynobs scenarios: no scenario found in:";
      for (const auto& d : app::scenario_dirs()) std::cerr << " " << d;
      std::cerr << "\n";
      return 1;
    }
    std::size_t width = 0;
    for (const auto& e : list) width = std::max(width, e.name.size());
    for (const auto& e : list)
      std::cout << e.name << std::string(width + 2 - e.name.size(), ' ')
                << (*paths ? e.path : e.summary) << "\n";
    return 0;
  };
}

const Command kScenarios("scenarios", "list the scenario names SCENARIO takes", setup);

}  // namespace
}  // namespace dynobs::cli
