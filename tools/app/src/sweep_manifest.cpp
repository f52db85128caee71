#include "dynobs/app/sweep_manifest.hpp"

#include <algorithm>
#include <stdexcept>

#include "dynobs/util/file.hpp"

namespace dynobs::app {

namespace {

constexpr const char* kFormat = "dynobs-sweep/1";

eval::Json settings_json(const Settings& settings) {
  eval::Json j = eval::Json::object();
  for (const auto& [k, v] : settings) j[k] = v;
  return j;
}

}  // namespace

std::string to_string(SweepBackend b) {
  switch (b) {
    case SweepBackend::Local:
      return "local";
    case SweepBackend::Slurm:
      return "slurm";
    case SweepBackend::Print:
      return "print";
  }
  return "local";
}

SweepBackend sweep_backend(const std::string& name) {
  for (auto b : {SweepBackend::Local, SweepBackend::Slurm, SweepBackend::Print})
    if (to_string(b) == name) return b;
  throw std::invalid_argument("backend '" + name + "': expected local, slurm or print");
}

std::size_t SweepManifest::tasks() const {
  const std::size_t per = std::max<std::size_t>(1, jobs_per_task);
  return (plan.jobs.size() + per - 1) / per;
}

std::pair<std::size_t, std::size_t> SweepManifest::task_jobs(std::size_t task) const {
  const std::size_t per = std::max<std::size_t>(1, jobs_per_task);
  const std::size_t first = std::min(task * per, plan.jobs.size());
  return {first, std::min(first + per, plan.jobs.size())};
}

eval::Json manifest_json(const SweepManifest& m) {
  eval::Json j = eval::Json::object();
  j["format"] = kFormat;
  j["scenario_file"] = m.plan.scenario_file;
  j["axes"] = m.plan.axes;
  j["backend"] = to_string(m.backend);
  j["jobs_per_task"] = m.jobs_per_task;
  j["tasks"] = m.tasks();
  j["slurm_args"] = m.slurm_args;
  j["dynobs"] = m.dynobs;
  eval::Json jobs = eval::Json::array();
  for (const auto& job : m.plan.jobs) {
    eval::Json e = eval::Json::object();
    e["name"] = job.name;
    e["result"] = "jobs/" + job.name + ".json";
    e["settings"] = settings_json(job.settings);
    jobs.push_back(std::move(e));
  }
  j["jobs"] = std::move(jobs);
  return j;
}

SweepManifest manifest_from_json(const eval::Json& j, const std::string& source) {
  try {
    if (j.at("format").get<std::string>() != kFormat)
      throw std::runtime_error("format '" + j.at("format").get<std::string>() + "', expected " +
                               kFormat);
    SweepManifest m;
    m.plan.scenario_file = j.at("scenario_file").get<std::string>();
    m.plan.axes = j.at("axes").get<std::vector<std::string>>();
    m.backend = sweep_backend(j.at("backend").get<std::string>());
    m.jobs_per_task = j.at("jobs_per_task").get<std::size_t>();
    if (m.jobs_per_task == 0) throw std::runtime_error("jobs_per_task: expected at least 1");
    m.slurm_args = j.at("slurm_args").get<std::vector<std::string>>();
    m.dynobs = j.at("dynobs").get<std::string>();
    const auto& jobs = j.at("jobs");
    m.plan.jobs.reserve(jobs.size());
    for (const auto& e : jobs) {
      SweepJob job;
      job.name = e.at("name").get<std::string>();
      for (const auto& [k, v] : e.at("settings").items())
        job.settings.emplace_back(k, v.get<std::string>());
      m.plan.jobs.push_back(std::move(job));
    }
    return m;
  } catch (const eval::Json::exception& e) {
    throw std::runtime_error(source + ": not a sweep manifest (" + e.what() + ")");
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
}

void write_manifest(const SweepDir& dir, const SweepManifest& m) {
  eval::write_json(dir.manifest(), manifest_json(m));
}

SweepManifest read_manifest(const SweepDir& dir) {
  const std::string path = dir.manifest();
  eval::Json j;
  try {
    j = eval::Json::parse(util::read_file(path));
  } catch (const eval::Json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return manifest_from_json(j, path);
}

}  // namespace dynobs::app
