#include "dynobs/app/sweep.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "dynobs/app/data_files.hpp"
#include "dynobs/app/jobs.hpp"
#include "dynobs/app/process.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/slurm.hpp"
#include "dynobs/app/sweep_results.hpp"
#include "dynobs/app/sweep_summary.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

/// One sweep command at a time per directory (array tasks write their own files, unlocked).
class DirLock {
 public:
  explicit DirLock(const SweepDir& dir) {
    fd_ = ::open(dir.lock().c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(dir.lock() + ": cannot create the sweep's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw std::runtime_error("another dynobs sweep is working in " + dir.root);
    }
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

std::string self_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("dynobs") : exe.string();
}

std::size_t auto_jobs_per_task(std::size_t jobs) {
  return std::max<std::size_t>(1, (jobs + kMaxArrayTasks - 1) / kMaxArrayTasks);
}

/// DIR/slurm.json: every submission ({job_id, tasks}) and the tasks that failed last.
eval::Json read_slurm_state(const SweepDir& dir) {
  std::error_code ec;
  if (!fs::exists(dir.slurm_state(), ec)) return eval::Json::object();
  try {
    eval::Json j = eval::Json::parse(util::read_file(dir.slurm_state()));
    if (j.is_object()) return j;
  } catch (const std::exception&) {
  }
  std::cerr << "sweep: warning: " << dir.slurm_state() << " is unreadable; starting it anew\n";
  return eval::Json::object();
}

/// The last array submitted for this sweep, if Slurm still has some of its tasks queued.
std::optional<eval::Json> active_submission(const SweepDir& dir) {
  const eval::Json state = read_slurm_state(dir);
  if (!state.contains("submissions") || state["submissions"].empty()) return std::nullopt;
  const eval::Json last = state["submissions"].back();
  try {
    const auto q = queued_tasks(last.at("job_id").get<std::string>());
    if (!q || q->total() > 0) return last;  // unknown counts as queued: never submit twice
  } catch (const std::exception&) {
    // No squeue here: this is not the cluster the array ran on.
  }
  return std::nullopt;
}

void remove_outputs(const SweepDir& dir) {
  std::error_code ec;
  for (const auto& p : {dir.csv(), dir.summary(), dir.plot()}) fs::remove(p, ec);
}

/// Refuses a directory that holds something other than a sweep.
void check_sweep_dir(const SweepDir& dir) {
  std::error_code ec;
  if (!fs::exists(dir.root, ec)) return;
  if (!fs::is_directory(dir.root, ec))
    throw std::runtime_error(dir.root + ": exists and is not a directory");
  if (fs::exists(dir.manifest(), ec) || fs::exists(dir.jobs(), ec)) return;
  if (!fs::is_empty(dir.root, ec))
    throw std::runtime_error(dir.root +
                             ": not empty and not a sweep directory (no manifest.json): "
                             "give a new or empty directory");
}

/// Slurm reads the log path from an #SBATCH line and expands % in it.
void check_slurm_path(const std::string& dir) {
  for (char c : dir)
    if (c == '%' || c == '\'' || c == '"' || c == '\\' ||
        std::isspace(static_cast<unsigned char>(c)))
      throw std::runtime_error(dir +
                               ": a Slurm sweep's directory path must not hold blanks, "
                               "quotes, backslashes or '%' (they would reach #SBATCH lines)");
}

void run_job(const SweepDir& dir, const SweepManifest& m, const SweepJob& job) {
  const JobScenario js = job_scenario(m.plan.scenario_file, job);
  RunOptions ro;
  ro.method = js.method;
  ro.threads = 1;  // parallelism comes from running several jobs at once
  ro.progress = false;
  write_job_result(dir.result(job), job, run_scenario(js.scenario, ro));
}

/// The tasks that hold at least one of `jobs` (sorted job indices).
std::vector<std::size_t> tasks_of_jobs(const SweepManifest& m,
                                       const std::vector<std::size_t>& jobs) {
  std::vector<std::size_t> tasks;
  const std::size_t per = std::max<std::size_t>(1, m.jobs_per_task);
  for (auto j : jobs)
    if (tasks.empty() || tasks.back() != j / per) tasks.push_back(j / per);
  return tasks;
}

std::string join_command(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) {
    const bool plain = a.find_first_of(" \t\n'\"\\$`*?[]{}()<>|&;#~!") == std::string::npos;
    s += (s.empty() ? "" : " ") + (plain && !a.empty() ? a : shell_quote(a));
  }
  return s;
}

void merge_results(const SweepDir& dir, const SweepPlan& plan, std::vector<JobResult>& results,
                   SweepReport& report) {
  std::size_t missing = 0;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].state != ResultState::Complete) {
      if (++missing <= 10) report.failures.push_back(plan.jobs[i].name + ": " + results[i].problem);
    }
  if (missing > 10)
    report.failures.push_back("... and " + std::to_string(missing - 10) + " more jobs");
  report.complete = missing == 0;
  if (!report.complete) return;
  util::write_file_atomic(dir.csv(), sweep_csv(plan, results));
  util::write_file_atomic(dir.summary(), summary_csv(plan, results));
  report.csv = dir.csv();
  report.summary = dir.summary();
  report.summary_text = summary_text(plan, results);
}

void run_local(const SweepDir& dir, const SweepManifest& m, const std::vector<std::size_t>& pending,
               const SweepOptions& o, SweepReport& report) {
  Progress progress("sweep", static_cast<double>(pending.size()), o.progress);
  std::mutex mutex;
  std::size_t done = 0;
  run_parallel(static_cast<int>(pending.size()), o.jobs, [&](int t) {
    const SweepJob& job = m.plan.jobs[pending[static_cast<std::size_t>(t)]];
    std::string failure;
    try {
      run_job(dir, m, job);
    } catch (const std::exception& e) {
      failure = job.name + ": " + e.what();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (!failure.empty()) report.failures.push_back(failure);
    progress.update(static_cast<double>(done),
                    std::to_string(done) + "/" + std::to_string(pending.size()) + " " + job.name);
  });
  progress.finish();
  report.ran = pending.size();
}

/// Waits until no task of array `job` is queued, with a progress line.
void wait_for_array(const std::string& job, std::size_t tasks, const SweepOptions& o) {
  using Clock = std::chrono::steady_clock;
  Progress progress("sweep", static_cast<double>(tasks), o.progress);
  const auto poll = std::chrono::duration<double>(std::max(0.05, o.poll_seconds));
  auto last_answer = Clock::now();
  while (true) {
    const auto q = queued_tasks(job);
    if (!q) {
      if (Clock::now() - last_answer > std::chrono::minutes(10))
        throw std::runtime_error("squeue has not answered for 10 minutes; Slurm job " + job +
                                 " may still run: dynobs sweep --resume picks it up");
      std::this_thread::sleep_for(poll);
      continue;
    }
    last_answer = Clock::now();
    if (q->total() == 0) break;
    const std::size_t left = std::min(tasks, q->total());
    progress.update(static_cast<double>(tasks - left),
                    "Slurm job " + job + ": " + std::to_string(q->running) + " running, " +
                        std::to_string(q->pending) + " pending of " + std::to_string(tasks) +
                        " tasks");
    std::this_thread::sleep_for(poll);
  }
  progress.finish("Slurm job " + job + " has left the queue");
}

void run_slurm(const SweepDir& dir, const SweepManifest& m, const std::vector<std::size_t>& pending,
               const SweepOptions& o, std::vector<JobResult>& results, SweepReport& report) {
  eval::Json state = read_slurm_state(dir);
  if (!state.contains("submissions")) state["submissions"] = eval::Json::array();
  std::string job;
  std::vector<std::size_t> tasks;
  if (const auto active = active_submission(dir)) {
    job = active->at("job_id").get<std::string>();
    tasks = parse_array_spec(active->at("tasks").get<std::string>());
    std::cerr << "sweep: Slurm job " << job << " of this sweep is still queued; waiting for it\n";
  } else {
    tasks = tasks_of_jobs(m, pending);
    const auto cmd = sbatch_command(dir.script(), tasks, m.slurm_args);
    job = sbatch_submit(cmd);
    eval::Json sub = eval::Json::object();
    sub["job_id"] = job;
    sub["tasks"] = array_spec(tasks);
    sub["command"] = cmd;
    state["submissions"].push_back(sub);
    eval::write_json(dir.slurm_state(), state);
    std::cerr << "sweep: submitted Slurm job " << job << " (" << tasks.size() << " array tasks, "
              << pending.size() << " jobs); waiting (interrupting leaves it "
              << "running: dynobs sweep --resume " << dir.root << " waits again)\n";
  }
  report.slurm_job = job;
  report.ran = pending.size();
  wait_for_array(job, tasks.size(), o);

  // The results decide; Slurm's states only say why. A shared file system may show files
  // written on other nodes a little late: look again before calling a finished task failed.
  std::map<std::size_t, std::string> states;
  std::vector<std::size_t> failed;
  for (int attempt = 0;; ++attempt) {
    failed.clear();
    for (auto t : tasks) {
      const auto [a, b] = m.task_jobs(t);
      bool ok = true;
      for (std::size_t j = a; j < b; ++j) {
        if (results[j].state != ResultState::Complete)
          results[j] = read_job_result(dir.result(m.plan.jobs[j]), m.plan.jobs[j]);
        ok = ok && results[j].state == ResultState::Complete;
      }
      if (!ok) failed.push_back(t);
    }
    states = task_states(job);
    bool late = false;
    for (auto t : failed) late = late || states.count(t) == 0 || states[t] == "COMPLETED";
    if (failed.empty() || !late || attempt == 3) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.2, o.poll_seconds)));
  }
  eval::Json failed_json = eval::Json::array();
  for (auto t : failed) {
    const auto [a, b] = m.task_jobs(t);
    const std::string st =
        states.count(t) ? states[t] : "no Slurm record: cancelled before it started, or purged";
    std::string names;
    eval::Json e = eval::Json::object();
    e["task"] = t;
    e["state"] = st;
    e["jobs"] = eval::Json::array();
    for (std::size_t j = a; j < b; ++j)
      if (results[j].state != ResultState::Complete) {
        names += (names.empty() ? "" : ", ") + m.plan.jobs[j].name;
        e["jobs"].push_back(m.plan.jobs[j].name);
      }
    failed_json.push_back(e);
    report.failures.push_back("task " + std::to_string(t) + " (" + st + "): " + names + "; log " +
                              dir.logs() + "/task-" + std::to_string(t) + ".out");
  }
  report.failed_tasks = failed;
  state["failed_tasks"] = failed_json;
  eval::write_json(dir.slurm_state(), state);
}

/// Runs what is left of the sweep of `m` in `dir` (locked by the caller).
SweepReport proceed(const SweepDir& dir, const SweepManifest& m, const SweepOptions& o) {
  SweepReport report;
  report.jobs = m.plan.jobs.size();
  std::vector<JobResult> results = read_results(dir, m.plan);
  std::vector<std::size_t> pending;
  std::size_t unreadable = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].state == ResultState::Complete) continue;
    pending.push_back(i);
    report.other_settings += results[i].state == ResultState::OtherSettings;
    unreadable += results[i].state == ResultState::Unreadable;
  }
  report.complete_before = report.jobs - pending.size();
  std::cerr << "sweep: " << report.jobs << " jobs, " << report.complete_before
            << " already complete";
  if (report.other_settings)
    std::cerr << ", " << report.other_settings << " made with other settings";
  if (unreadable) std::cerr << ", " << unreadable << " unreadable";
  std::cerr << "\n";

  if (!pending.empty()) {
    remove_outputs(dir);  // sweep.csv exists only as the merge of every job of this manifest
    if (m.backend != SweepBackend::Local) {
      check_slurm_path(dir.root);
      fs::create_directories(dir.logs());
      util::write_file_atomic(dir.script(),
                              sbatch_script(m.dynobs, dir.root, dir.logs(),
                                            "dynobs-" + fs::path(dir.root).filename().string()));
    }
    switch (m.backend) {
      case SweepBackend::Local:
        run_local(dir, m, pending, o, report);
        for (auto i : pending)
          results[i] = read_job_result(dir.result(m.plan.jobs[i]), m.plan.jobs[i]);
        break;
      case SweepBackend::Slurm:
        run_slurm(dir, m, pending, o, results, report);
        break;
      case SweepBackend::Print:
        report.submit_command =
            join_command(sbatch_command(dir.script(), tasks_of_jobs(m, pending), m.slurm_args));
        return report;
    }
  }
  if (!report.failures.empty()) return report;
  merge_results(dir, m.plan, results, report);
  if (report.complete && o.plot) {
    if (plot_sweep(dir, m.plan)) {
      report.plot = dir.plot();
    } else {
      std::cerr << "sweep: warning: the plot was not made (needs /usr/bin/python3 with "
                   "matplotlib)\n";
    }
  }
  return report;
}

SweepDir absolute_dir(const std::string& dir) {
  if (dir.empty()) throw std::runtime_error("no sweep directory given");
  return SweepDir{fs::absolute(dir).lexically_normal().string()};
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const std::string& dir_name, const SweepOptions& o) {
  const SweepDir dir = absolute_dir(dir_name);
  check_sweep_dir(dir);
  SweepManifest m;
  m.plan = plan_sweep(spec);  // everything checked before the directory is touched
  m.backend = o.backend.value_or(SweepBackend::Local);
  m.jobs_per_task = o.jobs_per_task ? o.jobs_per_task : auto_jobs_per_task(m.plan.jobs.size());
  m.slurm_args = o.slurm_args.value_or(std::vector<std::string>{});
  m.dynobs = self_executable();
  if (m.backend != SweepBackend::Local) check_slurm_path(dir.root);
  fs::create_directories(dir.jobs());
  const DirLock lock(dir);
  std::error_code ec;
  if (fs::exists(dir.manifest(), ec) &&
      util::read_file(dir.manifest()) != eval::json_text(manifest_json(m))) {
    if (const auto active = active_submission(dir))
      throw std::runtime_error("Slurm job " + active->at("job_id").get<std::string>() +
                               " of the sweep in " + dir.root +
                               " is still queued: wait for it (dynobs sweep --resume " + dir.root +
                               ") or cancel it (scancel) before planning another");
    remove_outputs(dir);
  }
  write_manifest(dir, m);
  return proceed(dir, m, o);
}

SweepReport resume_sweep(const std::string& dir_name, const SweepOptions& o) {
  const SweepDir dir = absolute_dir(dir_name);
  std::error_code ec;
  if (!fs::exists(dir.manifest(), ec))
    throw std::runtime_error(dir.root + ": no sweep to resume (no manifest.json)");
  const DirLock lock(dir);
  SweepManifest m = read_manifest(dir);
  const std::string before = eval::json_text(manifest_json(m));
  if (o.backend) m.backend = *o.backend;
  if (o.slurm_args) m.slurm_args = *o.slurm_args;
  m.dynobs = self_executable();
  if (eval::json_text(manifest_json(m)) != before) write_manifest(dir, m);
  return proceed(dir, m, o);
}

TaskReport run_sweep_task(const std::string& dir_name, std::size_t task) {
  const SweepDir dir = absolute_dir(dir_name);
  const SweepManifest m = read_manifest(dir);
  if (task >= m.tasks())
    throw std::runtime_error("task " + std::to_string(task) + ": the sweep in " + dir.root +
                             " has tasks 0.." + std::to_string(m.tasks() - 1));
  const auto [first, last] = m.task_jobs(task);
  int workers = 1;
  if (const char* cpus = std::getenv("SLURM_CPUS_PER_TASK"))
    workers = std::max(1, text::to_int<int>(cpus).value_or(1));
  TaskReport report;
  std::mutex mutex;
  run_parallel(static_cast<int>(last - first), workers, [&](int k) {
    const SweepJob& job = m.plan.jobs[first + static_cast<std::size_t>(k)];
    const auto start = std::chrono::steady_clock::now();
    std::string line;
    bool ran = false;
    if (read_job_result(dir.result(job), job).state == ResultState::Complete) {
      line = "already complete";
    } else {
      try {
        run_job(dir, m, job);
        ran = true;
        char took[32];
        std::snprintf(
            took, sizeof took, "%.1f s",
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        line = std::string("done in ") + took;
      } catch (const std::exception& e) {
        line = std::string("FAILED: ") + e.what();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    std::cerr << "sweep-task " << task << ": " << job.name << ": " << line << "\n";
    if (text::starts_with(line, "FAILED")) {
      report.failures.push_back(job.name + ": " + line.substr(8));
    } else if (ran) {
      ++report.ran;
    } else {
      ++report.skipped;
    }
  });
  return report;
}

void merge_sweep(const SweepDir& dir, const SweepPlan& plan, SweepReport& report) {
  std::vector<JobResult> results = read_results(dir, plan);
  merge_results(dir, plan, results, report);
}

bool plot_sweep(const SweepDir& dir, const SweepPlan& plan) {
  const std::string script = find_data_file("plot_sweep.py");
  if (script.empty()) return false;
  const std::string x = plan.axes.size() > 2 ? plan.axes[2] : "method";
  const CommandResult r = run_command({"/usr/bin/python3", script, dir.summary(), dir.plot(), x});
  if (!r.started || r.status != 0) {
    if (!r.err.empty()) std::cerr << r.err;
    return false;
  }
  return true;
}

}  // namespace dynobs::app
