#include "dynobs/app/faults.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <sstream>

#include "dynobs/app/data_files.hpp"
#include "dynobs/app/jobs.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::app {

namespace {

constexpr double kNa = std::numeric_limits<double>::quiet_NaN();

// A simulated run kept in memory: every frame with its ground truth, and the sensor poses.
struct Recorded {
  std::vector<sim::SimFrame> frames;
  std::vector<std::size_t> poses_at;  // poses known when frame k completed
  std::vector<Pose> poses;
  Trajectory truth;
};

Recorded simulate(const io::Scenario& s) {
  Recorded rec;
  sim::Simulation simulation = open_simulation(s);
  while (!simulation.done()) {
    if (!simulation.step()) continue;
    rec.frames.push_back(simulation.take_frame());
    rec.poses_at.push_back(simulation.sensor_poses().size());
  }
  rec.poses = simulation.sensor_poses();
  for (const Pose& p : rec.poses) rec.truth.push(p);
  return rec;
}

// The perception of `method` on `rec` under `fault`, fed and scored as run_scenario() does.
FaultRun perceive(const Recorded& rec, const io::Scenario& s, const std::string& method,
                  const FaultSpec& fault) {
  FaultRun r;
  r.scenario = s.name();
  r.method = method;
  r.seed = static_cast<int>(s.sim.seed);
  r.fault = fault;
  r.frames = static_cast<int>(rec.frames.size());
  RunOptions ro;
  ro.method = method;
  Pipeline pipeline(pipeline_config(s, ro));
  eval::MotOptions mo;
  mo.max_dist = s.scoring.max_dist;
  mo.min_visible_points = s.scoring.min_visible_points;
  eval::MotAccumulator mot(mo);
  const FaultInjector inject(fault, s.sim.seed, s.sim.duration);
  Trajectory fed;
  std::size_t n = 0;
  double previous_stamp = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < rec.frames.size(); ++k) {
    const sim::SimFrame& f = rec.frames[k];
    for (; n < rec.poses_at[k]; ++n) fed.push(inject.pose(rec.poses[n], f.scan.index, rec.truth));
    fed.trim_before(f.scan.stamp - 2.0);
    if (!inject.delivers(f.scan.index)) continue;
    Scan scan = f.scan;
    inject.apply(scan, fed, previous_stamp);
    previous_stamp = scan.stamp;
    const FrameResult out = pipeline.process(scan, fed);
    mot.add_frame(scan.index, out.time, f.gt, out.tracks);
    ++r.frames_delivered;
    r.points_delivered += static_cast<long>(scan.points.size());
  }
  r.report = eval::make_report(mot);
  return r;
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string rate_text(double rate) {
  return io::format_exact(rate);
}

template <typename F>
MeanStd over(const FaultStudyResult& res, const std::string& scenario, const std::string& method,
             FaultKind kind, double rate, F f) {
  std::vector<double> v;
  for (const auto& r : res.runs) {
    if (r.scenario != scenario || r.method != method || r.fault.kind != kind ||
        r.fault.rate != rate)
      continue;
    const double x = f(r);
    if (std::isfinite(x)) v.push_back(x);
  }
  return mean_std(v);
}

std::vector<std::string> scenario_names(const FaultStudyResult& res) {
  std::vector<std::string> names;
  for (const auto& r : res.runs)
    if (names.empty() || names.back() != r.scenario) {
      bool seen = false;
      for (const auto& n : names) seen = seen || n == r.scenario;
      if (!seen) names.push_back(r.scenario);
    }
  return names;
}

eval::Json mean_std_json(const MeanStd& s) {
  eval::Json v = eval::Json::object();
  v["mean"] = eval::rounded(s.mean, 6);
  v["std"] = eval::rounded(s.std, 6);
  v["n"] = s.n;
  return v;
}

bool plot(const std::string& dir) {
  const std::string script = find_data_file("plot_faults.py");
  if (script.empty()) return false;
  const std::string cmd =
      "/usr/bin/python3 '" + script + "' '" + dir + "/faults.json' '" + dir + "/faults.png'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

std::vector<double> study_rates(const FaultStudyOptions& o, FaultKind kind) {
  return o.rates.empty() ? default_fault_rates(kind) : o.rates;
}

OutputPlan fault_study_outputs(const FaultStudyOptions& o,
                               const std::vector<io::Scenario>& scenarios) {
  OutputPlan plan;
  for (const auto& s : scenarios) plan.merge(scenario_inputs(s));
  plan.directory("--out", o.out);
  return plan;
}

FaultStudyResult run_fault_study(const FaultStudyOptions& o) {
  FaultStudyResult res;
  res.options = o;
  if (o.seeds < 1) throw std::invalid_argument("faults: no seeds");
  std::vector<io::Scenario> scenarios;
  for (const auto& name : o.scenarios) {
    scenarios.push_back(load_scenario_with(name, "", o.duration, o.sets));
    io::check_csv_text(scenarios.back().name(), "scenario name");
  }
  for (FaultKind kind : o.kinds)
    for (double rate : study_rates(o, kind)) check_fault_rate(kind, rate);
  fault_study_outputs(o, scenarios).prepare(o.force);
  StagedDirectory stage(o.out);

  // The distinct faults: every kind's non-zero rates, and one no-fault run shared by the kinds.
  std::vector<FaultSpec> specs;
  bool any_zero = false;
  for (FaultKind kind : o.kinds)
    for (double rate : study_rates(o, kind)) {
      if (rate == 0) {
        any_zero = true;
      } else {
        specs.push_back({kind, rate});
      }
    }
  if (any_zero) specs.insert(specs.begin(), FaultSpec{FaultKind::Drop, 0.0});

  const std::size_t per_seed = o.methods.size() * specs.size();
  const double total =
      static_cast<double>(scenarios.size() * static_cast<std::size_t>(o.seeds) * per_seed);
  Progress progress("faults", total, o.progress);
  std::mutex mutex;
  int done = 0;
  for (const auto& base : scenarios) {
    for (int k = 0; k < o.seeds; ++k) {
      io::Scenario s = base;
      s.sim.seed = static_cast<std::uint64_t>(o.first_seed + k);
      if (o.progress)
        std::fprintf(stderr, "faults: simulating %s seed %d (%.0f s)\n", s.name().c_str(),
                     o.first_seed + k, s.sim.duration);
      const Recorded rec = simulate(s);
      std::vector<FaultRun> runs(per_seed);
      run_parallel(static_cast<int>(per_seed), o.jobs, [&](int i) {
        const std::size_t m = static_cast<std::size_t>(i) / specs.size();
        const FaultSpec& spec = specs[static_cast<std::size_t>(i) % specs.size()];
        FaultRun r = perceive(rec, s, o.methods[m], spec);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        progress.update(done, std::to_string(done) + "/" + std::to_string(int(total)) + " runs (" +
                                  s.name() + " seed " + std::to_string(s.sim.seed) + " " +
                                  o.methods[m] + " " + to_string(spec.kind) + " " +
                                  rate_text(spec.rate) + ": MOTA " +
                                  fmt(100 * r.report.mot.mota, 1) + "%)");
        runs[static_cast<std::size_t>(i)] = std::move(r);
      });
      // In study order; the no-fault run stands for rate 0 in every kind.
      for (std::size_t m = 0; m < o.methods.size(); ++m)
        for (FaultKind kind : o.kinds)
          for (double rate : study_rates(o, kind)) {
            std::size_t j = 0;
            while (
                !(rate == 0 ? specs[j].rate == 0 : specs[j].kind == kind && specs[j].rate == rate))
              ++j;
            FaultRun r = runs[m * specs.size() + j];
            r.fault = {kind, rate};
            res.runs.push_back(std::move(r));
          }
    }
  }
  progress.finish(std::to_string(int(total)) + " perception runs");
  if (!stage.path().empty()) {
    const std::string dir = stage.path();
    util::write_file_atomic(dir + "/faults.csv", fault_study_csv(res));
    eval::write_json(dir + "/faults.json", fault_study_json(res));
    res.plotted = o.plot && plot(dir);
    stage.commit();
  }
  return res;
}

std::string fault_study_csv(const FaultStudyResult& res) {
  std::ostringstream os;
  os << "scenario,method,seed,fault,rate,unit,frames,frames_delivered,points_delivered,num_gt,"
        "num_matches,num_misses,num_fp,num_switches,miss_rate,fp_rate,mismatch_rate,mota,motp\n";
  for (const auto& r : res.runs) {
    const auto& m = r.report.mot;
    os << r.scenario << "," << r.method << "," << r.seed << "," << to_string(r.fault.kind) << ","
       << rate_text(r.fault.rate) << "," << fault_unit(r.fault.kind) << "," << r.frames << ","
       << r.frames_delivered << "," << r.points_delivered << "," << m.num_gt << "," << m.num_matches
       << "," << m.num_misses << "," << m.num_fp << "," << m.num_switches << ","
       << fmt(m.miss_rate, 6) << "," << fmt(m.fp_rate, 6) << "," << fmt(m.mismatch_rate, 6) << ","
       << fmt(m.mota, 6) << "," << fmt(m.motp, 6) << "\n";
  }
  return os.str();
}

eval::Json fault_study_json(const FaultStudyResult& res) {
  using eval::Json;
  const FaultStudyOptions& o = res.options;
  Json j = Json::object();
  j["study"] = "faults";
  j["first_seed"] = o.first_seed;
  j["seeds"] = o.seeds;
  j["scenarios"] = scenario_names(res);
  j["methods"] = o.methods;
  Json kinds = Json::array();
  for (FaultKind kind : o.kinds) {
    Json k = Json::object();
    k["fault"] = to_string(kind);
    k["unit"] = fault_unit(kind);
    Json rates = Json::array();
    for (double r : study_rates(o, kind)) rates.push_back(eval::rounded(r, 6));
    k["rates"] = rates;
    kinds.push_back(k);
  }
  j["faults"] = kinds;
  Json cells = Json::array();
  for (const auto& scenario : scenario_names(res))
    for (const auto& method : o.methods)
      for (FaultKind kind : o.kinds)
        for (double rate : study_rates(o, kind)) {
          Json c = Json::object();
          c["scenario"] = scenario;
          c["method"] = method;
          c["fault"] = to_string(kind);
          c["rate"] = eval::rounded(rate, 6);
          auto cell = [&](auto f) {
            return mean_std_json(over(res, scenario, method, kind, rate, f));
          };
          c["mota"] = cell([](const FaultRun& r) { return r.report.mot.mota; });
          c["miss_rate"] = cell([](const FaultRun& r) { return r.report.mot.miss_rate; });
          c["fp_rate"] = cell([](const FaultRun& r) { return r.report.mot.fp_rate; });
          c["mismatch_rate"] = cell([](const FaultRun& r) { return r.report.mot.mismatch_rate; });
          c["motp"] = cell([](const FaultRun& r) { return r.report.mot.motp; });
          c["frames_delivered"] =
              cell([](const FaultRun& r) { return static_cast<double>(r.frames_delivered); });
          cells.push_back(c);
        }
  j["cells"] = cells;
  Json runs = Json::array();
  for (const auto& r : res.runs) {
    Json q = Json::object();
    q["scenario"] = r.scenario;
    q["method"] = r.method;
    q["seed"] = r.seed;
    q["fault"] = to_string(r.fault.kind);
    q["rate"] = eval::rounded(r.fault.rate, 6);
    q["frames"] = r.frames;
    q["frames_delivered"] = r.frames_delivered;
    q["points_delivered"] = r.points_delivered;
    q["mota"] = eval::rounded(r.report.mot.mota);
    q["motp"] = eval::rounded(r.report.mot.motp);
    q["miss_rate"] = eval::rounded(r.report.mot.miss_rate);
    q["fp_rate"] = eval::rounded(r.report.mot.fp_rate);
    q["mismatch_rate"] = eval::rounded(r.report.mot.mismatch_rate);
    q["num_gt"] = r.report.mot.num_gt;
    q["num_switches"] = r.report.mot.num_switches;
    runs.push_back(q);
  }
  j["runs"] = runs;
  return j;
}

std::string fault_study_table(const FaultStudyResult& res) {
  const FaultStudyOptions& o = res.options;
  const auto scenarios = scenario_names(res);
  std::ostringstream os;
  os << "MOTA (%), mean ± std over seeds " << o.first_seed << ".." << o.first_seed + o.seeds - 1
     << "\n\n| fault | rate |";
  for (const auto& s : scenarios)
    for (const auto& m : o.methods) os << " " << (scenarios.size() > 1 ? s + " " : "") << m << " |";
  os << "\n|---|---|";
  for (std::size_t i = 0; i < scenarios.size() * o.methods.size(); ++i) os << "---|";
  os << "\n";
  for (FaultKind kind : o.kinds)
    for (double rate : study_rates(o, kind)) {
      os << "| " << to_string(kind) << " | " << rate_text(rate) << " " << fault_unit(kind) << " |";
      for (const auto& s : scenarios)
        for (const auto& m : o.methods) {
          const MeanStd v =
              over(res, s, m, kind, rate, [](const FaultRun& r) { return r.report.mot.mota; });
          os << " "
             << (v.n == 0   ? "n/a"
                 : v.n == 1 ? fmt(100 * v.mean, 1)
                            : fmt(100 * v.mean, 1) + " ± " + fmt(100 * v.std, 1))
             << " |";
        }
      os << "\n";
    }
  return os.str();
}

}  // namespace dynobs::app
