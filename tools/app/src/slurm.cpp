#include "dynobs/app/slurm.hpp"

#include <stdexcept>

#include "dynobs/app/process.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::app {

namespace {

/// Why a Slurm command failed, in one line.
std::string complaint(const std::vector<std::string>& argv, const CommandResult& r) {
  std::string why = std::string(text::trim(r.err.empty() ? r.out : r.err));
  if (!r.started) why += " (is this a Slurm login node? --backend print writes the script only)";
  return argv[0] + " failed: " + (why.empty() ? "exit " + std::to_string(r.status) : why);
}

/// Splits "JOB_TASKS" of squeue/sacct: the task ids of TASKS ("3", "[4-7]"), or none if the line
/// is not of job `job_id` (e.g. a step "12_3.batch").
std::vector<std::size_t> tasks_of(const std::string& id, const std::string& job_id) {
  if (!text::starts_with(id, job_id + "_")) return {};
  const std::string tasks = id.substr(job_id.size() + 1);
  if (tasks.find('.') != std::string::npos) return {};
  try {
    return parse_array_spec(tasks);
  } catch (const std::invalid_argument&) {
    return {};
  }
}

}  // namespace

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string array_spec(const std::vector<std::size_t>& tasks) {
  std::string out;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(tasks[i]);
    if (j > i) out += "-" + std::to_string(tasks[j]);
    i = j + 1;
  }
  return out;
}

std::vector<std::size_t> parse_array_spec(const std::string& spec) {
  std::string s = spec;
  if (s.size() >= 2 && s.front() == '[' && s.back() == ']') s = s.substr(1, s.size() - 2);
  const auto pct = s.find('%');  // a throttle ("0-9%2") limits, it does not select
  if (pct != std::string::npos) s = s.substr(0, pct);
  std::vector<std::size_t> out;
  for (const auto& item : text::split(s, ',')) {
    const auto dash = item.find('-');
    const auto a = text::to_int<std::size_t>(item.substr(0, dash));
    const auto b = dash == std::string::npos ? a : text::to_int<std::size_t>(item.substr(dash + 1));
    if (!a || !b || *b < *a || *b - *a > 10'000'000)
      throw std::invalid_argument("array list '" + spec + "': expected N or N-M items");
    for (std::size_t t = *a; t <= *b; ++t) out.push_back(t);
  }
  return out;
}

std::string sbatch_script(const std::string& dynobs, const std::string& dir,
                          const std::string& logs, const std::string& job_name) {
  return "#!/bin/bash\n"
         "# A dynobs sweep as a Slurm job array: array task N runs the jobs of chunk N of\n"
         "# " +
         dir +
         "/manifest.json, each writing its own result file. Submitted by\n"
         "# `dynobs sweep --backend slurm`; options given on the sbatch command line win.\n"
         "#SBATCH --job-name=" +
         job_name +
         "\n"
         "#SBATCH --output=" +
         logs +
         "/task-%a.out\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=1\n"
         "exec " +
         shell_quote(dynobs) + " sweep-task " + shell_quote(dir) +
         " \"${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}\"\n";
}

std::vector<std::string> sbatch_command(const std::string& script,
                                        const std::vector<std::size_t>& tasks,
                                        const std::vector<std::string>& slurm_args) {
  std::vector<std::string> cmd = {"sbatch", "--parsable", "--array=" + array_spec(tasks)};
  cmd.insert(cmd.end(), slurm_args.begin(), slurm_args.end());
  cmd.push_back(script);
  return cmd;
}

std::string sbatch_submit(const std::vector<std::string>& command) {
  const CommandResult r = run_command(command);
  if (!r.started || r.status != 0) throw std::runtime_error(complaint(command, r));
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string first = text::split(r.out, '\n').front();
  const std::string id = text::split(first, ';').front();
  if (!text::to_int<long long>(id))
    throw std::runtime_error("sbatch printed '" + std::string(text::trim(r.out)) +
                             "', not a job id");
  return id;
}

std::optional<ArrayQueue> queued_tasks(const std::string& job_id) {
  const std::vector<std::string> cmd = {"squeue", "--noheader", "--array", "--jobs=" + job_id,
                                        "--format=%i|%T"};
  const CommandResult r = run_command(cmd);
  if (!r.started) throw std::runtime_error(complaint(cmd, r));
  // A job that left slurmctld's memory is "Invalid job id": nothing of it is queued.
  if (r.status != 0)
    return r.err.find("Invalid job id") != std::string::npos
               ? std::optional<ArrayQueue>(ArrayQueue{})
               : std::nullopt;
  ArrayQueue q;
  for (const auto& line : text::split_list(r.out, '\n')) {
    const auto f = text::split(line, '|');
    if (f.size() < 2) continue;
    const std::size_t n = std::max<std::size_t>(1, tasks_of(f[0], job_id).size());
    if (f[1] == "PENDING") {
      q.pending += n;
    } else if (f[1] == "RUNNING") {
      q.running += n;
    } else {
      q.other += n;
    }
  }
  return q;
}

std::map<std::size_t, std::string> task_states(const std::string& job_id) {
  std::map<std::size_t, std::string> out;
  const CommandResult acct = run_command({"sacct", "--noheader", "--parsable2", "--allocations",
                                          "--jobs=" + job_id, "--format=JobID,State,ExitCode"});
  if (acct.started && acct.status == 0 && !text::trim(acct.out).empty()) {
    for (const auto& line : text::split_list(acct.out, '\n')) {
      const auto f = text::split(line, '|');
      if (f.size() < 3) continue;
      std::string state = text::split_words(f[1]).empty() ? f[1] : text::split_words(f[1])[0];
      if (state == "FAILED") state += " (exit " + text::split(f[2], ':').front() + ")";
      for (auto t : tasks_of(f[0], job_id)) out[t] = state;
    }
    return out;
  }
  const CommandResult q = run_command(
      {"squeue", "--noheader", "--array", "--states=all", "--jobs=" + job_id, "--format=%i|%T"});
  if (!q.started || q.status != 0) return out;
  for (const auto& line : text::split_list(q.out, '\n')) {
    const auto f = text::split(line, '|');
    if (f.size() < 2) continue;
    for (auto t : tasks_of(f[0], job_id)) out[t] = f[1];
  }
  return out;
}

}  // namespace dynobs::app
