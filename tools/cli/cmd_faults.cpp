// dynobs faults: MOTA under faults injected between the sensor and the perception.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "dynobs/app/faults.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::cli {
namespace {

std::string kind_list() {
  std::ostringstream os;
  for (auto k : app::all_fault_kinds()) {
    os << (k == app::all_fault_kinds().front() ? "" : ", ") << app::to_string(k) << " (";
    for (double r : app::default_fault_rates(k)) os << (r == 0 ? "" : " ") << r;
    os << " " << app::fault_unit(k) << ")";
  }
  return os.str();
}

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs faults [--scenarios LIST] [--seeds A..B] [--methods LIST] [--faults "
           "LIST] [--rates LIST]\n"
           "                     [--duration D] [--set key=value]... [--out DIR [--force]] "
           "[--jobs J] [--no-plot] [--quiet]",
           "Simulates each scenario and seed once, then runs the perception of each method on it "
           "again under\n"
           "every fault at every rate, injected between the sensor and the perception (seeded: "
           "the same seed\n"
           "gives the same faults), and scores it against the true ground truth. Dropped frames "
           "are not scored;\n"
           "blinded frames are (they arrive empty). Writes DIR/faults.csv (one row per run), "
           "faults.json\n"
           "(mean ± std per fault and rate) and faults.png (MOTA against the rate, one panel per "
           "fault), and\n"
           "prints the MOTA table.\n"
           "Faults and their default rates: " +
               kind_list() + ".\n");
  struct Flags {
    app::FaultStudyOptions study;
    std::string seeds = "1..3", methods = "paper,dynobs", scenarios = "table2_pedestrians", faults,
                rates;
    bool quiet = false, no_plot = false;
  };
  auto f = std::make_shared<Flags>();
  f->study.out = "results/faults";
  app::FaultStudyOptions& o = f->study;
  app.add_option("--scenarios", f->scenarios, "default table2_pedestrians (names or paths)")
      ->type_name("LIST");
  app.add_option("--seeds", f->seeds, "seeds A to B, or the one seed S (default 1..3)")
      ->type_name("A..B");
  app.add_option("--methods", f->methods, "default paper,dynobs")->type_name("LIST");
  app.add_option("--faults", f->faults, "the faults to study (default: all)")->type_name("LIST");
  app.add_option("--rates", f->rates,
                 "the same rates for every fault, in each fault's unit (default: each fault's)")
      ->type_name("LIST");
  app.add_option("--duration", o.duration, "override every scenario's duration (s)")
      ->type_name("D");
  repeatable(app.add_option("--set", o.sets, "scenario override for every run; repeatable")
                 ->type_name("key=value"));
  app.add_option("--out", o.out, "the study's directory, new or empty (default results/faults)")
      ->type_name("DIR");
  app.add_flag("--force", o.force, "replace the contents of a non-empty --out DIR");
  app.add_option("--jobs", o.jobs, "perception runs in parallel (default: one per core)")
      ->type_name("J")
      ->check(unnamed(CLI::Range(0, 4096)));
  app.add_flag("--no-plot", f->no_plot, "do not draw faults.png");
  app.add_flag("--quiet", f->quiet, "no progress lines");
  return [f] {
    app::FaultStudyOptions& o = f->study;
    const auto [first, last] = seed_range(f->seeds);
    if (last - first >= 1000) throw UsageError("--seeds " + f->seeds + ": at most 1000 seeds");
    o.first_seed = first;
    o.seeds = last - first + 1;
    o.methods = text::split_list(f->methods);
    o.scenarios = text::split_list(f->scenarios);
    if (o.methods.empty() || o.scenarios.empty())
      throw UsageError("empty --methods or --scenarios");
    if (!f->faults.empty()) {
      o.kinds.clear();
      for (const auto& name : text::split_list(f->faults)) {
        try {
          o.kinds.push_back(app::fault_kind_from_string(name));
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string("--faults: ") + e.what());
        }
      }
    }
    if (!f->rates.empty())
      for (const auto& r : text::split_list(f->rates)) {
        const auto v = text::to_double(r);
        if (!v || !std::isfinite(*v))
          throw UsageError("--rates: expected numbers, got '" + r + "'");
        o.rates.push_back(*v);
      }
    o.progress = !f->quiet;
    o.plot = !f->no_plot;
    const auto res = app::run_fault_study(o);
    std::cout << app::fault_study_table(res);
    if (o.plot && !res.plotted)
      std::cerr << "dynobs faults: warning: faults.png was not made (needs /usr/bin/python3 with "
                   "matplotlib)\n";
    std::cout << "\nwritten: " << o.out << "/faults.csv, faults.json"
              << (res.plotted ? ", faults.png" : "") << "\n";
    return 0;
  };
}

const Command kFaults("faults", "MOTA under injected sensor, pose and timing faults", setup);

}  // namespace
}  // namespace dynobs::cli
