// The options every scenario command shares: --seed, --duration, --set key=value (repeatable).
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/outputs.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/sim/simulation.hpp"

namespace dynobs::app {

/// Loads SCENARIO, then applies --seed S, --duration D and each "key=value" of --set in order.
io::Scenario load_scenario_with(const std::string& path, const std::string& seed,
                                const std::string& duration, const std::vector<std::string>& sets);

/// Resolves a scenario argument: an existing path as given, else NAME or NAME.yaml in the first of
/// scenario_dirs() that has it (as its canonical path, links resolved).
std::string find_scenario(const std::string& arg);

/// The simulation of `scenario` (threads as sim::Simulation's); a configuration the simulator
/// refuses (an actor route into a fixed geom, ...) is an io::ConfigError naming the scenario file.
sim::Simulation open_simulation(const io::Scenario& scenario, int threads = 0);

/// The files `scenario` reads (its YAML file, its scene, its scan-pattern CSV) as plan inputs.
OutputPlan scenario_inputs(const io::Scenario& scenario);

}  // namespace dynobs::app
