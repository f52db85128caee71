#include "dynobs/app/sweep_results.hpp"

#include <filesystem>
#include <limits>
#include <sstream>

#include "dynobs/app/jobs.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/util/file.hpp"

namespace dynobs::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

JobResult not_complete(ResultState state, std::string problem) {
  JobResult r;
  r.state = state;
  r.problem = std::move(problem);
  return r;
}

/// True if `json` (an object) holds exactly `settings`, in order.
bool same_settings(const eval::Json& json, const Settings& settings) {
  if (!json.is_object() || json.size() != settings.size()) return false;
  std::size_t i = 0;
  for (const auto& [k, v] : json.items()) {
    if (k != settings[i].first || !v.is_string() ||
        v.get_ref<const std::string&>() != settings[i].second)
      return false;
    ++i;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& sweep_metric_keys() {
  static const std::vector<std::string> keys = {
      "mota",          "motp",         "miss_rate",           "fp_rate",
      "mismatch_rate", "num_gt",       "num_matches",         "num_misses",
      "num_fp",        "num_switches", "position_error_mean", "velocity_error_mean"};
  return keys;
}

JobResult read_job_result(const std::string& path, const SweepJob& job) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return not_complete(ResultState::Missing, "no result");
  eval::Json j;
  try {
    j = eval::Json::parse(util::read_file(path));
  } catch (const std::exception& e) {
    return not_complete(ResultState::Unreadable, std::string("unreadable: ") + e.what());
  }
  if (!j.is_object() || !j.contains("settings"))
    return not_complete(ResultState::Unreadable, "unreadable: not a job result");
  if (!same_settings(j["settings"], job.settings))
    return not_complete(ResultState::OtherSettings, "made with other settings");
  const auto metrics = j.find("metrics");
  if (metrics == j.end() || !metrics->is_object())
    return not_complete(ResultState::Unreadable, "unreadable: no metrics");
  JobResult r;
  r.state = ResultState::Complete;
  for (const auto& k : sweep_metric_keys()) {
    const auto v = metrics->find(k);
    std::string cell;
    double value = kNaN;
    if (v == metrics->end()) {
      // absent: an empty cell
    } else if (v->is_null()) {
      cell = "null";
    } else if (v->is_number_float()) {
      value = v->get<double>();
      cell = io::format_fixed(value, 6);
    } else if (v->is_number()) {
      value = v->get<double>();
      cell = std::to_string(v->get<long long>());
    } else {
      return not_complete(ResultState::Unreadable, "unreadable: metric " + k + " is no number");
    }
    r.cells.push_back(std::move(cell));
    r.values.push_back(value);
  }
  return r;
}

void write_job_result(const std::string& path, const SweepJob& job, const RunResult& run) {
  eval::Json j = eval::Json::object();
  j["job"] = job.name;
  eval::Json settings = eval::Json::object();
  for (const auto& [k, v] : job.settings) settings[k] = v;
  j["settings"] = std::move(settings);
  const eval::Json body = run_json(run);
  for (const auto& [k, v] : body.items()) j[k] = v;
  eval::write_json(path, j);
}

std::vector<JobResult> read_results(const SweepDir& dir, const SweepPlan& plan, int workers) {
  std::vector<JobResult> out(plan.jobs.size());
  run_parallel(static_cast<int>(plan.jobs.size()), workers, [&](int i) {
    const auto& job = plan.jobs[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(i)] = read_job_result(dir.result(job), job);
  });
  return out;
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<JobResult>& results) {
  std::ostringstream csv;
  csv << "job";
  for (const auto& a : plan.axes) csv << "," << a;
  for (const auto& k : sweep_metric_keys()) csv << "," << k;
  csv << "\n";
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    const SweepJob& job = plan.jobs[i];
    csv << job.name;
    for (const auto& a : plan.axes) {
      const std::string* v = find_setting(job.settings, a);
      csv << "," << (v ? *v : "");
    }
    for (const auto& c : results[i].cells) csv << "," << c;
    csv << "\n";
  }
  return csv.str();
}

}  // namespace dynobs::app
