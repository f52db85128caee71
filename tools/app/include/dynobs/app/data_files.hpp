// Where the dynobs executable finds its data (scenarios, scenes, the plot script) without knowing
// where its sources were: next to itself, installed or in the build tree.
//   installed:   PREFIX/bin/dynobs  ->  PREFIX/share/dynobs/{scenarios,scenes,plot_speed.py}
//   build tree:  build/dynobs       ->  build/share/dynobs/... (links to the source tree)
// Scenario names are also looked up in the directories of $DYNOBS_SCENARIO_PATH (colon-separated),
// first.
#pragma once

#include <string>
#include <vector>

namespace dynobs::app {

/// The data directories, in search order: EXE_DIR/../share/dynobs, then EXE_DIR/share/dynobs.
std::vector<std::string> data_dirs();

/// The directories a scenario name is looked up in: $DYNOBS_SCENARIO_PATH's, then
/// DATA_DIR/scenarios of each data directory.
std::vector<std::string> scenario_dirs();

/// A scenario that a name finds.
struct ScenarioEntry {
  std::string name;     ///< what SCENARIO takes (the file name without .yaml)
  std::string path;     ///< the file
  std::string summary;  ///< its first comment line ("" if none)
};

/// Every scenario a name finds, in the order of scenario_dirs() (the first of a name wins), sorted
/// by name within a directory.
std::vector<ScenarioEntry> list_scenarios();

/// The path of data file `name` (e.g. "plot_speed.py") in the first data directory that has it,
/// or "" if none has.
std::string find_data_file(const std::string& name);

}  // namespace dynobs::app
