// The sweep directory: its layout, and its manifest (manifest.json), the one description of a
// sweep that every backend, every array task and every resume reads: each job's name, result
// file and full settings, how the jobs are cut into array tasks, and how they are run.
//   DIR/manifest.json   the plan (this file's format: "dynobs-sweep/1")
//   DIR/jobs/NAME.json  one result per job, written atomically by whoever ran it
//   DIR/sweep.sbatch    the array script (slurm, print)      DIR/logs/task-N.out  its logs
//   DIR/slurm.json      submissions and failed tasks         DIR/sweep.csv, summary.csv, sweep.png
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/app/sweep_plan.hpp"
#include "dynobs/eval/json.hpp"

namespace dynobs::app {

/// Where the jobs run.
enum class SweepBackend {
  Local,  ///< on this machine's cores
  Slurm,  ///< as a Slurm job array, submitted and waited for
  Print   ///< the manifest and the array script only; the user submits
};

/// "local", "slurm", "print".
std::string to_string(SweepBackend backend);
/// The backend named `name`; throws std::invalid_argument.
SweepBackend sweep_backend(const std::string& name);

/// The paths of a sweep directory.
struct SweepDir {
  std::string root;
  std::string manifest() const { return root + "/manifest.json"; }
  std::string jobs() const { return root + "/jobs"; }
  std::string result(const SweepJob& job) const { return jobs() + "/" + job.name + ".json"; }
  std::string script() const { return root + "/sweep.sbatch"; }
  std::string logs() const { return root + "/logs"; }
  std::string slurm_state() const { return root + "/slurm.json"; }
  std::string csv() const { return root + "/sweep.csv"; }
  std::string summary() const { return root + "/summary.csv"; }
  std::string plot() const { return root + "/sweep.png"; }
  std::string lock() const { return root + "/.lock"; }
};

/// A planned sweep and how it runs.
struct SweepManifest {
  SweepPlan plan;
  SweepBackend backend = SweepBackend::Local;
  std::size_t jobs_per_task = 1;        ///< consecutive jobs of one array task
  std::vector<std::string> slurm_args;  ///< passed to sbatch before the script
  std::string dynobs;                   ///< the executable the array tasks run (absolute)

  /// The number of array tasks.
  std::size_t tasks() const;
  /// Jobs [first, last) of array task `task`.
  std::pair<std::size_t, std::size_t> task_jobs(std::size_t task) const;
};

/// The manifest as JSON.
eval::Json manifest_json(const SweepManifest& manifest);
/// The manifest of `json`; throws std::runtime_error("SOURCE: ...") on anything missing or wrong.
SweepManifest manifest_from_json(const eval::Json& json, const std::string& source);
/// Writes DIR/manifest.json atomically.
void write_manifest(const SweepDir& dir, const SweepManifest& manifest);
/// Reads DIR/manifest.json; throws naming the file.
SweepManifest read_manifest(const SweepDir& dir);

}  // namespace dynobs::app
