#include "dynobs/app/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <mutex>
#include <sstream>

#include "dynobs/app/data_files.hpp"
#include "dynobs/app/jobs.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::app {

namespace {

struct Published {
  const char* label;
  double miss, fp, mismatch, mota;  // Table 2 (%), NaN where not published
  double pos, vel;                  // Table 3 (m, m/s)
};
constexpr double kNa = std::numeric_limits<double>::quiet_NaN();

std::vector<Published> published(const std::string& table) {
  if (table == "table3")
    return {{"ref [28] (published)", kNa, kNa, kNa, kNa, 0.45, 0.55},
            {"paper's method (published)", kNa, kNa, kNa, kNa, 0.32, 0.39}};
  return {{"ref [19] (published)", 5.4, 9.2, 10.6, 74.8, kNa, kNa},
          {"ref [21] (published)", 7.7, 8.3, 8.6, 75.4, kNa, kNa},
          {"paper's method (published)", 3.5, 5.0, 4.2, 87.3, kNa, kNa}};
}

std::string method_label(const std::string& m) {
  if (m == "paper") return "dynobs: paper's method";
  if (m == "baseline-nn")
    return "dynobs: baseline (a) nearest-point motion, no validity checks (refs [19],[21] style)";
  if (m == "baseline-centroid-kf")
    return "dynobs: baseline (b) centroid constant-velocity KF (ref [28] style)";
  if (m == "dynobs")
    return "dynobs: **dynobs method** (paper + free space, object decisions; beyond the paper)";
  return "dynobs: " + m;
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string fmt_ms(const MeanStd& s, double scale, int digits) {
  if (s.n == 0 || !std::isfinite(s.mean)) return "n/a";
  if (s.n == 1) return fmt(s.mean * scale, digits);
  return fmt(s.mean * scale, digits) + " ± " + fmt(s.std * scale, digits);
}

template <typename F>
MeanStd over_runs(const ExperimentCell& c, F f) {
  std::vector<double> v;
  for (const auto& r : c.runs) {
    const double x = f(r);
    if (std::isfinite(x)) v.push_back(x);
  }
  return mean_std(v);
}

double dyn_iou(const RunResult& r) {
  return r.report.points ? r.report.points->dynamic_iou : kNa;
}

double dyn_fraction(const RunResult& r) {
  return r.report.points ? r.report.points->dynamic_fraction : kNa;
}

}  // namespace

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.std = kNa;
    return s;
  }
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

std::vector<PairedMargin> paired_margins(const ExperimentResult& res,
                                         const std::string& reference) {
  std::vector<PairedMargin> out;
  for (const auto& ref : res.cells) {
    if (ref.method != reference) continue;
    for (const auto& c : res.cells) {
      if (c.scenario != ref.scenario || c.method == reference) continue;
      PairedMargin m;
      m.scenario = c.scenario;
      m.method = c.method;
      std::vector<double> diff;
      for (const auto& a : ref.runs) {
        for (const auto& b : c.runs) {
          if (b.seed != a.seed) continue;
          const double d = a.report.mot.mota - b.report.mot.mota;
          if (!std::isfinite(d)) continue;
          diff.push_back(d);
          m.wins += d > 0.0;
        }
      }
      if (diff.empty()) continue;
      m.difference = mean_std(diff);
      out.push_back(m);
    }
  }
  return out;
}

OutputPlan experiment_outputs(const ExperimentOptions& o,
                              const std::vector<io::Scenario>& scenarios) {
  OutputPlan plan;
  for (const auto& s : scenarios) plan.merge(scenario_inputs(s));
  if (o.out.empty()) return plan;
  plan.destination("--out", o.out);
  for (const char* ext : {".md", ".json", ".csv"}) plan.file("--out", o.out + "/" + o.name + ext);
  if (o.name == "table3") plan.file("--out", o.out + "/table3_speed.png");
  return plan;
}

ExperimentResult run_experiment(const ExperimentOptions& o) {
  ExperimentResult result;
  result.options = o;
  // One job per (scenario, seed): the seed is simulated once and every method perceives the
  // same frames (a method does not change what the simulator produces).
  struct Job {
    std::size_t scenario;
    int seed;
  };
  std::vector<Job> jobs;
  std::vector<io::Scenario> scenarios;
  for (const auto& name : o.scenarios) {
    io::Scenario s = load_scenario_with(name, "", o.duration, o.sets);
    for (const auto& m : o.methods) {
      result.cells.push_back(ExperimentCell{s.name(), m, {}});
      result.cells.back().runs.resize(static_cast<std::size_t>(o.seeds));
    }
    for (int k = 0; k < o.seeds; ++k) jobs.push_back(Job{scenarios.size(), o.first_seed + k});
    scenarios.push_back(std::move(s));
  }
  experiment_outputs(o, scenarios).prepare(false);
  const std::size_t per_scenario = o.methods.size();
  const std::size_t total_runs = jobs.size() * per_scenario;
  Progress progress(o.name, static_cast<double>(total_runs), o.progress);
  std::mutex mutex;
  std::size_t done = 0;
  run_parallel(static_cast<int>(jobs.size()), o.jobs, [&](int i) {
    const Job& job = jobs[static_cast<std::size_t>(i)];
    io::Scenario s = scenarios[job.scenario];
    s.sim.seed = static_cast<std::uint64_t>(job.seed);
    RunOptions ro;
    ro.threads = 1;  // parallelism comes from running several jobs at once
    ro.progress = false;
    std::vector<RunResult> runs = run_scenario_methods(s, ro, o.methods);
    std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t m = 0; m < per_scenario; ++m)
      result.cells[job.scenario * per_scenario + m]
          .runs[static_cast<std::size_t>(job.seed - o.first_seed)] = std::move(runs[m]);
    done += per_scenario;
    progress.update(static_cast<double>(done),
                    std::to_string(done) + "/" + std::to_string(total_runs) +
                        " runs (last: " + s.name() + " seed " + std::to_string(job.seed) + ", " +
                        std::to_string(per_scenario) + " methods)");
  });
  progress.finish(std::to_string(total_runs) + " runs");
  return result;
}

std::string experiment_markdown(const ExperimentResult& res) {
  const auto& o = res.options;
  std::ostringstream md;
  const bool t3 = o.name == "table3";
  md << "# " << (t3 ? "Table 3: motion estimation errors" : "Table 2: dynamic obstacle detection")
     << "\n\n";
  md << "Each dynobs row is the mean ± sample std over " << o.seeds << " seeds (" << o.first_seed
     << ".." << o.first_seed + o.seeds - 1
     << "); the published rows are the paper's (Xia, Song, Peng, Drones 2025), "
     << "measured in their Gazebo world, not in this one.\n\n";
  std::vector<std::string> seen;
  for (const auto& cell : res.cells) {
    if (std::find(seen.begin(), seen.end(), cell.scenario) != seen.end()) continue;
    seen.push_back(cell.scenario);
    md << "## " << cell.scenario << "\n\n";
    if (!t3) {
      md << "| Method | Miss rate (%) | False positive rate (%) | Mismatch rate (%) | MOTA (%) | "
            "MOTP (m) | Dynamic-point IoU (%) | Points labelled dynamic (%) | Detection latency "
            "(s) "
            "| Dynamic track reports |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& p : published(o.name))
        md << "| " << p.label << " | " << fmt(p.miss, 1) << " | " << fmt(p.fp, 1) << " | "
           << fmt(p.mismatch, 1) << " | " << fmt(p.mota, 1) << " | n/a | n/a | n/a | n/a | n/a |\n";
    } else {
      md << "| Method | Position error (m) | Velocity error (m/s) | Position RMSE (m) | Velocity "
            "RMSE (m/s) | "
            "MOTA (%) | Matched frames |\n|---|---|---|---|---|---|---|\n";
      for (const auto& p : published(o.name))
        md << "| " << p.label << " | " << fmt(p.pos, 2) << " | " << fmt(p.vel, 2)
           << " | n/a | n/a | n/a | n/a |\n";
    }
    for (const auto& c : res.cells) {
      if (c.scenario != cell.scenario) continue;
      const auto mota = over_runs(c, [](const RunResult& r) { return r.report.mot.mota; });
      if (!t3) {
        md << "| " << method_label(c.method) << " | "
           << fmt_ms(over_runs(c, [](const RunResult& r) { return r.report.mot.miss_rate; }), 100,
                     1)
           << " | "
           << fmt_ms(over_runs(c, [](const RunResult& r) { return r.report.mot.fp_rate; }), 100, 1)
           << " | "
           << fmt_ms(over_runs(c, [](const RunResult& r) { return r.report.mot.mismatch_rate; }),
                     100, 1)
           << " | " << fmt_ms(mota, 100, 1) << " | "
           << fmt_ms(over_runs(c, [](const RunResult& r) { return r.report.mot.motp; }), 1, 3)
           << " | " << fmt_ms(over_runs(c, dyn_iou), 100, 1) << " | "
           << fmt_ms(over_runs(c, dyn_fraction), 100, 2) << " | "
           << fmt_ms(over_runs(c, [](const RunResult& r) { return r.report.latency.mean; }), 1, 2)
           << " | "
           << fmt_ms(over_runs(c,
                               [](const RunResult& r) {
                                 return static_cast<double>(r.dynamic_track_frames);
                               }),
                     1, 0)
           << " |\n";
      } else {
        md << "| " << method_label(c.method) << " | "
           << fmt_ms(
                  over_runs(
                      c, [](const RunResult& r) { return r.report.motion.overall.position.mean; }),
                  1, 3)
           << " | "
           << fmt_ms(
                  over_runs(
                      c, [](const RunResult& r) { return r.report.motion.overall.velocity.mean; }),
                  1, 3)
           << " | "
           << fmt_ms(
                  over_runs(
                      c, [](const RunResult& r) { return r.report.motion.overall.position.rmse; }),
                  1, 3)
           << " | "
           << fmt_ms(
                  over_runs(
                      c, [](const RunResult& r) { return r.report.motion.overall.velocity.rmse; }),
                  1, 3)
           << " | " << fmt_ms(mota, 100, 1) << " | "
           << fmt_ms(over_runs(c,
                               [](const RunResult& r) {
                                 return static_cast<double>(r.report.motion.overall.position.count);
                               }),
                     1, 0)
           << " |\n";
      }
    }
    md << "\n";
  }
  if (!t3) {
    const std::vector<PairedMargin> margins = paired_margins(res, "dynobs");
    if (!margins.empty()) {
      md << "## Margin of the dynobs method, seed by seed\n\n"
            "MOTA of dynobs minus the method's on the same seed (mean ± sample std over the "
            "seeds; a hard seed is hard for every method, so this spread, not either method's, "
            "says whether the lead is more than seed-to-seed chance), and the seeds dynobs won.\n\n"
            "| Scenario | Method | dynobs − method (MOTA points) | Seeds won |\n"
            "|---|---|---|---|\n";
      for (const auto& m : margins)
        md << "| " << m.scenario << " | " << m.method << " | " << fmt_ms(m.difference, 100, 1)
           << " | " << m.wins << " of " << m.difference.n << " |\n";
      md << "\n";
    }
  }
  md << "Miss, false-positive and mismatch rates are CLEAR MOT's f_n, f_p, f_m (counts over the "
        "number of "
        "visible moving obstacles summed over frames); MOTA = 1 − (f_n + f_p + f_m). Static-only "
        "scenarios have "
        "no ground-truth objects, so their rates are n/a: see the dynamic track count in the "
        "JSON.\n";
  return md.str();
}

std::string experiment_csv(const ExperimentResult& res) {
  std::ostringstream os;
  os << "scenario,method,seed,frames,num_gt,num_matches,num_misses,num_fp,num_switches,miss_rate,"
        "fp_rate,"
        "mismatch_rate,mota,motp,position_error,velocity_error,position_rmse,velocity_rmse,dynamic_"
        "iou,"
        "latency,dynamic_track_frames,dynamic_fraction\n";
  for (const auto& c : res.cells)
    for (const auto& r : c.runs) {
      const auto& m = r.report.mot;
      const auto& e = r.report.motion.overall;
      os << c.scenario << "," << c.method << "," << r.seed << "," << r.frames << "," << m.num_gt
         << "," << m.num_matches << "," << m.num_misses << "," << m.num_fp << "," << m.num_switches
         << "," << fmt(m.miss_rate, 6) << "," << fmt(m.fp_rate, 6) << "," << fmt(m.mismatch_rate, 6)
         << "," << fmt(m.mota, 6) << "," << fmt(m.motp, 6) << "," << fmt(e.position.mean, 6) << ","
         << fmt(e.velocity.mean, 6) << "," << fmt(e.position.rmse, 6) << ","
         << fmt(e.velocity.rmse, 6) << "," << fmt(dyn_iou(r), 6) << ","
         << fmt(r.report.latency.mean, 6) << "," << r.dynamic_track_frames << ","
         << fmt(dyn_fraction(r), 6) << "\n";
    }
  return os.str();
}

eval::Json experiment_json(const ExperimentResult& res) {
  using eval::Json;
  Json j = Json::object();
  j["table"] = res.options.name;
  j["seeds"] = res.options.seeds;
  j["first_seed"] = res.options.first_seed;
  Json pubs = Json::array();
  for (const auto& p : published(res.options.name)) {
    Json q = Json::object();
    q["label"] = p.label;
    q["miss_rate"] = eval::rounded(p.miss / 100, 4);
    q["fp_rate"] = eval::rounded(p.fp / 100, 4);
    q["mismatch_rate"] = eval::rounded(p.mismatch / 100, 4);
    q["mota"] = eval::rounded(p.mota / 100, 4);
    q["position_error"] = eval::rounded(p.pos, 3);
    q["velocity_error"] = eval::rounded(p.vel, 3);
    pubs.push_back(q);
  }
  j["published"] = pubs;
  Json cells = Json::array();
  for (const auto& c : res.cells) {
    Json cj = Json::object();
    cj["scenario"] = c.scenario;
    cj["method"] = c.method;
    auto add = [&](const char* key, const MeanStd& s) {
      Json v = Json::object();
      v["mean"] = eval::rounded(s.mean, 6);
      v["std"] = eval::rounded(s.std, 6);
      v["n"] = s.n;
      cj[key] = v;
    };
    add("mota", over_runs(c, [](const RunResult& r) { return r.report.mot.mota; }));
    add("miss_rate", over_runs(c, [](const RunResult& r) { return r.report.mot.miss_rate; }));
    add("fp_rate", over_runs(c, [](const RunResult& r) { return r.report.mot.fp_rate; }));
    add("mismatch_rate",
        over_runs(c, [](const RunResult& r) { return r.report.mot.mismatch_rate; }));
    add("motp", over_runs(c, [](const RunResult& r) { return r.report.mot.motp; }));
    add("position_error",
        over_runs(c, [](const RunResult& r) { return r.report.motion.overall.position.mean; }));
    add("velocity_error",
        over_runs(c, [](const RunResult& r) { return r.report.motion.overall.velocity.mean; }));
    add("dynamic_iou", over_runs(c, dyn_iou));
    add("dynamic_fraction", over_runs(c, dyn_fraction));
    add("latency", over_runs(c, [](const RunResult& r) { return r.report.latency.mean; }));
    Json runs = Json::array();
    for (const auto& r : c.runs) runs.push_back(run_json(r));
    cj["runs"] = runs;
    cells.push_back(cj);
  }
  j["cells"] = cells;
  Json margins = Json::array();
  for (const auto& m : paired_margins(res, "dynobs")) {
    Json q = Json::object();
    q["scenario"] = m.scenario;
    q["method"] = m.method;
    q["mota_difference_mean"] = eval::rounded(m.difference.mean, 6);
    q["mota_difference_std"] = eval::rounded(m.difference.std, 6);
    q["seeds"] = m.difference.n;
    q["seeds_won"] = m.wins;
    margins.push_back(q);
  }
  j["dynobs_margins"] = margins;
  return j;
}

bool plot_speed_figure(const std::string& out_dir, const ExperimentResult& res) {
  for (const auto& c : res.cells) {
    if (c.runs.empty()) continue;
    eval::write_speed_series_csv(out_dir + "/table3_speed_" + c.scenario + "_" + c.method + ".csv",
                                 c.runs.front().report.motion.series);
  }
  const std::string script = find_data_file("plot_speed.py");
  if (script.empty()) return false;
  const std::string cmd =
      "/usr/bin/python3 '" + script + "' '" + out_dir + "' '" + out_dir + "/table3_speed.png'";
  return std::system(cmd.c_str()) == 0;
}

bool plot_mota_figure(const std::string& out_dir) {
  const std::string script = find_data_file("plot_mota.py");
  if (script.empty()) return false;
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out_dir + "/table2.json' '" +
                          out_dir + "/table2_mota.png'";
  return std::system(cmd.c_str()) == 0;
}

std::string write_experiment(const ExperimentResult& res, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/" + res.options.name;
  const std::string md = experiment_markdown(res);
  util::write_file_atomic(base + ".md", md);
  util::write_file_atomic(base + ".csv", experiment_csv(res));
  eval::write_json(base + ".json", experiment_json(res));
  return md;
}

}  // namespace dynobs::app
