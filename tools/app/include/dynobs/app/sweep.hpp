// Parameter sweeps and Monte Carlo campaigns (dynobs sweep): every combination of seeds, methods
// and scenario values, on local cores or as a Slurm job array, one result file per job, merged
// into sweep.csv and a per-setting summary. Whatever the backend, the same rules hold: each job
// writes its own result atomically; a rerun or a resume runs only the jobs whose result is
// missing, unreadable or made with other settings; the merge is in manifest order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/app/sweep_manifest.hpp"
#include "dynobs/app/sweep_plan.hpp"

namespace dynobs::app {

/// The most array tasks dynobs makes by itself (Slurm's default MaxArraySize is 1001).
constexpr std::size_t kMaxArrayTasks = 1000;

/// How to run a sweep.
struct SweepOptions {
  std::optional<SweepBackend> backend;  ///< unset: local for a new sweep, the manifest's on resume
  int jobs = 0;                         ///< local: jobs at a time (0: one per core)
  std::size_t jobs_per_task = 0;        ///< slurm/print (0: enough for <= kMaxArrayTasks tasks)
  std::optional<std::vector<std::string>> slurm_args;  ///< sbatch options (unset: the manifest's)
  double poll_seconds = 10;                            ///< slurm: how often squeue is asked
  bool plot = false;                                   ///< also draw DIR/sweep.png once complete
  bool progress = true;                                ///< progress line on stderr
};

/// What a sweep command did.
struct SweepReport {
  std::size_t jobs = 0;                   ///< in the manifest
  std::size_t complete_before = 0;        ///< whose result was already there
  std::size_t other_settings = 0;         ///< whose result was made with other settings (run again)
  std::size_t ran = 0;                    ///< run (locally) or submitted (in array tasks) this time
  std::vector<std::string> failures;      ///< one line per failed job (local) or task (slurm)
  std::vector<std::size_t> failed_tasks;  ///< slurm: the array tasks --resume resubmits
  std::string slurm_job;                  ///< slurm: the job id waited for
  std::string submit_command;             ///< print: the sbatch command that runs the rest
  bool complete = false;                  ///< every job has its result; the files are merged
  std::string csv, summary, plot;         ///< the files written ("" if not)
  std::string summary_text;               ///< MOTA per setting (summary_text())
};

/// Plans the sweep (plan_sweep()), writes DIR/manifest.json (and DIR/sweep.sbatch for slurm and
/// print), then runs what is left (see resume_sweep()). DIR must be empty, new, or a sweep's.
SweepReport run_sweep(const SweepSpec& spec, const std::string& dir, const SweepOptions& options);

/// Continues the sweep of DIR/manifest.json: runs its jobs without a complete result (local),
/// resubmits exactly the array tasks that hold them (slurm; if its last array is still queued,
/// waits for that one instead) or prints the sbatch command for them (print); merges once every
/// job is complete. Failed jobs or tasks are listed, never merged.
SweepReport resume_sweep(const std::string& dir, const SweepOptions& options);

/// What one array task did.
struct TaskReport {
  std::size_t ran = 0, skipped = 0;   ///< jobs run; jobs already complete
  std::vector<std::string> failures;  ///< one line per failed job
};

/// `dynobs sweep-task DIR TASK`: runs the jobs of array task `task` of DIR/manifest.json that
/// have no complete result ($SLURM_CPUS_PER_TASK at a time); a failed job does not stop the others.
TaskReport run_sweep_task(const std::string& dir, std::size_t task);

/// Reads every result of the plan; if all are complete writes DIR/sweep.csv and DIR/summary.csv
/// atomically and sets report.csv, .summary, .summary_text and .complete; else lists up to ten
/// incomplete jobs in report.failures.
void merge_sweep(const SweepDir& dir, const SweepPlan& plan, SweepReport& report);

/// Draws DIR/sweep.png from DIR/summary.csv (MOTA against the first swept value, or the method,
/// with 95 % interval error bars) with /usr/bin/python3 and matplotlib; false if it could not.
bool plot_sweep(const SweepDir& dir, const SweepPlan& plan);

}  // namespace dynobs::app
