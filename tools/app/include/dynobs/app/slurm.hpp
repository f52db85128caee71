// The Slurm commands a sweep uses: sbatch --parsable submits a job array of a batch script,
// squeue follows it, sacct tells how each array task ended (squeue --states=all where the
// cluster keeps no accounting, while slurmctld still remembers the tasks).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dynobs::app {

/// `s` quoted for a POSIX shell ('...', with ' written '\'').
std::string shell_quote(const std::string& s);

/// Slurm's --array list of sorted task ids, ranges merged: {0, 1, 2, 5, 7, 8} -> "0-2,5,7-8".
std::string array_spec(const std::vector<std::size_t>& tasks);

/// The task ids of an --array list ("0-2,5", "[0-2,5]", "7"); throws std::invalid_argument.
std::vector<std::size_t> parse_array_spec(const std::string& spec);

/// A batch script whose array task N runs `DYNOBS sweep-task DIR N`, its output in
/// LOGS/task-N.out, one CPU per task.
std::string sbatch_script(const std::string& dynobs, const std::string& dir,
                          const std::string& logs, const std::string& job_name);

/// The command that submits array tasks `tasks` of `script`: sbatch --parsable --array=LIST
/// SLURM_ARGS... SCRIPT.
std::vector<std::string> sbatch_command(const std::string& script,
                                        const std::vector<std::size_t>& tasks,
                                        const std::vector<std::string>& slurm_args);

/// Runs the sbatch command; returns the job id; throws std::runtime_error with sbatch's message.
std::string sbatch_submit(const std::vector<std::string>& command);

/// The tasks of an array still in the queue.
struct ArrayQueue {
  std::size_t pending = 0, running = 0, other = 0;  ///< other: completing, suspended, ...
  /// All of them.
  std::size_t total() const { return pending + running + other; }
};

/// squeue's view of job `job_id`: an empty queue once every task has left it; nullopt if
/// squeue did not answer (slurmctld busy or unreachable: ask again later).
std::optional<ArrayQueue> queued_tasks(const std::string& job_id);

/// How each task of array `job_id` ended, by task id: COMPLETED, CANCELLED, TIMEOUT,
/// OUT_OF_MEMORY, "FAILED (exit 1)", ...; from sacct, or from squeue --states=all where
/// accounting is off. Tasks neither knows are absent.
std::map<std::size_t, std::string> task_states(const std::string& job_id);

}  // namespace dynobs::app
