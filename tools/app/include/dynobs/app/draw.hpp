// The drawing use cases (videos, stills, the live view) as the dynobs executable reaches them:
// they live in a module, libdynobs_draw.so, loaded on first use, so that the commands that draw
// nothing never load OSMesa, LLVM, libav or GLFW (0.2 s and 80 MiB of start-up otherwise).
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/draw_options.hpp"
#include "dynobs/app/run.hpp"

namespace dynobs::app {

/// What the module exports (as `dynobs_draw_module`); the functions of video.hpp and view.hpp.
struct DrawModule {
  int abi;  ///< kDrawModuleAbi of the build that made the module
  RunResult (*run_with_video)(const io::Scenario& scenario, RunOptions run,
                              const VideoOptions& video);
  long (*view_run)(const io::Scenario& scenario, RunOptions run, const ViewOptions& view);
};
/// Changes whenever DrawModule or the types it passes change layout.
constexpr int kDrawModuleAbi = 1;

/// Where the module is looked for, in order: $DYNOBS_DRAW_MODULE, beside the executable (the
/// build tree), then PREFIX/LIBDIR/dynobs for an installed PREFIX/bin/dynobs.
std::vector<std::string> draw_module_paths();

/// The module, loaded on the first call; std::runtime_error naming the paths tried and the
/// loader's message if it cannot be loaded or is from another build.
const DrawModule& draw_module();

}  // namespace dynobs::app
