// Running another program (sbatch, squeue, sacct, the plot script) without a shell: arguments are
// passed as they are, never re-split or expanded, and its output is captured.
#pragma once

#include <string>
#include <vector>

namespace dynobs::app {

/// How a program ended and what it printed.
struct CommandResult {
  bool started = false;  ///< false if it could not be run (not found, not executable)
  int status = -1;       ///< its exit code; 128 + N if killed by signal N
  std::string out, err;  ///< what it wrote to stdout and stderr
};

/// Runs argv[0] (looked up in PATH) with the arguments argv[1..], waits for it and returns its
/// exit code and output; stdin is /dev/null.
CommandResult run_command(const std::vector<std::string>& argv);

}  // namespace dynobs::app
