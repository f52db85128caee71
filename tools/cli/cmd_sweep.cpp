// dynobs sweep SCENARIO --out DIR --seeds LIST --set key=v1,v2 ... [--backend local|slurm|print]:
// a parameter sweep or Monte Carlo campaign, on local cores or as a Slurm job array, one result
// file per job, merged into sweep.csv and summary.csv; `dynobs sweep --resume DIR` continues one.
// dynobs sweep-task DIR TASK: what each array task runs.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/seeds.hpp"
#include "dynobs/app/sweep.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::cli {
namespace {

/// Prints what the sweep did; returns the exit code (1 if jobs or tasks failed).
int report(const app::SweepReport& r, const std::string& dir) {
  if (!r.failures.empty()) {
    std::cerr << "sweep: "
              << (r.failed_tasks.empty() ? "incomplete, jobs failed:" : "array tasks failed:")
              << "\n";
    for (const auto& f : r.failures) std::cerr << "  " << f << "\n";
    std::cerr << "sweep: run what failed again with: dynobs sweep --resume " << dir << "\n";
    return 1;
  }
  if (!r.submit_command.empty()) {
    std::cout << "sweep: wrote " << dir << "/manifest.json and " << dir << "/sweep.sbatch; submit "
              << "with\n  " << r.submit_command << "\nthen merge with: dynobs sweep --resume "
              << dir << "\n";
    return 0;
  }
  if (!r.complete) {
    std::cout << "sweep: " << r.jobs << " jobs planned in " << dir << "/manifest.json\n";
    return 0;
  }
  std::cout << "sweep: " << r.jobs << " results merged into " << r.csv << "; per setting in "
            << r.summary << (r.plot.empty() ? "" : "; plot " + r.plot) << "\n"
            << r.summary_text;
  return 0;
}

Action setup(CLI::App& app) {
  describe(
      app,
      "usage: dynobs sweep SCENARIO --out DIR [--seeds LIST] [--set key=v1,v2]... "
      "[--methods m1,m2] [--duration S]\n"
      "                    [--backend local|slurm|print] [--jobs N] [--jobs-per-task N] "
      "[--slurm-args \"...\"] [--plot]\n"
      "       dynobs sweep --resume DIR [--backend B] [--slurm-args \"...\"] [--plot]",
      "Runs SCENARIO for every combination of seeds, methods and --set values. DIR/manifest.json "
      "lists every\n"
      "job with its full settings; each job writes DIR/jobs/<name>.json atomically. Jobs "
      "whose result exists\n"
      "with the same settings are not run again, so a rerun or --resume continues where a "
      "sweep stopped.\n"
      "Once every job has its result they are merged, in manifest order, into DIR/sweep.csv "
      "(one row per job)\n"
      "and DIR/summary.csv (per setting: mean, std and 95 % interval over the seeds); --plot "
      "draws MOTA\n"
      "against the first swept value into DIR/sweep.png.\n"
      "Backends: local runs N jobs at a time on this machine; slurm submits a job array "
      "(sbatch --parsable,\n"
      "each task runs `dynobs sweep-task DIR TASK` on a chunk of jobs), follows it with "
      "squeue, lists failed\n"
      "tasks (--resume resubmits exactly those) and merges when it ends; print writes the "
      "manifest and\n"
      "DIR/sweep.sbatch and prints the sbatch command. Seeds: N, A..B, or lists of them "
      "(1..5, 1,3, 6..10);\n"
      "at most 100000 jobs per sweep.\n");
  struct Flags {
    std::string scenario, out, resume, seeds, methods, duration, backend, slurm_args;
    std::vector<std::string> sets;
    int jobs = 0;
    std::size_t jobs_per_task = 0;
    double poll = 10;
    bool plot = false, quiet = false;
  };
  auto f = std::make_shared<Flags>();
  app.add_option("SCENARIO", f->scenario, "a scenario YAML file, or a name from scenarios/")
      ->type_name("");
  app.add_option("--out", f->out, "the sweep directory (new, empty, or a sweep's)")
      ->type_name("DIR");
  app.add_option("--resume", f->resume, "continue the sweep in DIR (its manifest.json)")
      ->type_name("DIR");
  app.add_option("--seeds", f->seeds, "seeds: N, A..B or a list (default: the scenario's)")
      ->type_name("LIST");
  repeatable(app.add_option("--set", f->sets,
                            "a swept scenario value (perception.<param>, sensor.<field>, "
                            "drone.speed, ...); a key given twice sweeps all its values")
                 ->type_name("key=v1,v2"));
  app.add_option("--methods", f->methods, "perception methods (default paper)")->type_name("LIST");
  app.add_option("--duration", f->duration, "override the duration (s)")->type_name("S");
  app.add_option("--backend", f->backend, "local (default), slurm or print")
      ->type_name("B")
      ->check(unnamed(CLI::IsMember({"local", "slurm", "print"})));
  app.add_option("--jobs", f->jobs, "local: jobs at a time (default: one per core)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(0, 4096)));
  app.add_option("--jobs-per-task", f->jobs_per_task,
                 "slurm/print: jobs per array task (default: enough for at most 1000 tasks)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(1, 100000)));
  CLI::Option* slurm_args =
      app.add_option("--slurm-args", f->slurm_args,
                     "slurm/print: sbatch options, blank-separated (e.g. \"--partition=short "
                     "--time=01:00:00 --mem=2G\"); on --resume they replace the sweep's (\"\": "
                     "none)")
          ->type_name("\"...\"");
  app.add_option("--poll", f->poll, "slurm: seconds between squeue calls (default 10)")
      ->type_name("S")
      ->check(positive());
  app.add_flag("--plot", f->plot, "draw DIR/sweep.png (MOTA with 95 % intervals)");
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f, slurm_args] {
    app::SweepOptions o;
    if (!f->backend.empty()) o.backend = app::sweep_backend(f->backend);
    if (slurm_args->count() > 0) {
      const bool new_sweep = f->resume.empty();
      if (o.backend == app::SweepBackend::Local || (new_sweep && !o.backend))
        throw UsageError("--slurm-args: only with --backend slurm or print");
      o.slurm_args = text::split_words(f->slurm_args);
    }
    o.jobs = f->jobs;
    o.jobs_per_task = f->jobs_per_task;
    o.poll_seconds = f->poll;
    o.plot = f->plot;
    o.progress = !f->quiet;
    if (!f->resume.empty()) {
      if (!f->scenario.empty() || !f->out.empty() || !f->seeds.empty() || !f->sets.empty() ||
          !f->methods.empty() || !f->duration.empty() || f->jobs_per_task)
        throw UsageError(
            "--resume DIR takes the sweep from DIR/manifest.json: give no SCENARIO, "
            "--out, --seeds, --set, --methods, --duration or --jobs-per-task");
      return report(app::resume_sweep(f->resume, o), f->resume);
    }
    if (f->scenario.empty()) throw UsageError("give a SCENARIO (or --resume DIR)");
    if (f->out.empty()) throw UsageError("--out DIR is required");
    app::SweepSpec spec;
    spec.scenario = f->scenario;
    if (!f->seeds.empty()) {
      try {
        spec.seeds = app::parse_seeds(f->seeds);
      } catch (const std::invalid_argument& e) {
        throw UsageError("--seeds " + f->seeds + ": " + e.what());
      }
    }
    if (!f->methods.empty()) spec.methods = text::split_list(f->methods);
    spec.duration = f->duration;
    for (const auto& kv : f->sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--set " + kv + ": expected key=v1,v2,...");
      spec.sets.push_back(app::SweepAxis{kv.substr(0, eq), text::split_list(kv.substr(eq + 1))});
    }
    try {
      return report(app::run_sweep(spec, f->out, o), f->out);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  };
}

Action setup_task(CLI::App& app) {
  describe(app, "usage: dynobs sweep-task DIR TASK",
           "Runs the jobs of array task TASK of the sweep in DIR (DIR/manifest.json), skipping "
           "those whose\n"
           "result is already complete; what each task of `dynobs sweep --backend slurm` runs. "
           "Jobs run\n"
           "$SLURM_CPUS_PER_TASK at a time (default 1). Exit code 1 if a job failed.\n");
  struct Flags {
    std::string dir;
    std::size_t task = 0;
  };
  auto f = std::make_shared<Flags>();
  app.add_option("DIR", f->dir, "the sweep directory")->required()->type_name("");
  app.add_option("TASK", f->task, "the array task (SLURM_ARRAY_TASK_ID)")
      ->required()
      ->type_name("");
  return [f] {
    const auto r = app::run_sweep_task(f->dir, f->task);
    std::cerr << "sweep-task " << f->task << ": " << r.ran << " jobs run, " << r.skipped
              << " already complete, " << r.failures.size() << " failed\n";
    return r.failures.empty() ? 0 : 1;
  };
}

const Command kSweep("sweep", "parameter sweeps and seed campaigns, local or on Slurm, resumable",
                     setup);
const Command kSweepTask("sweep-task", "run one array task of a sweep (what Slurm runs)",
                         setup_task);

}  // namespace
}  // namespace dynobs::cli
