// dynobs scan-pattern --preset P --frames N --out F.csv: the LiDAR model's scan pattern as a CSV.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/scan_pattern.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app, "usage: dynobs scan-pattern --preset P --frames N --out F.csv [--set key=value]...",
           "Writes N frames of the simulated AVIA scan pattern in the layout of Livox's Gazebo "
           "plugin\n"
           "(Time/s,Azimuth/deg,Zenith/deg, Zenith = 90 deg - elevation) plus a `line` column.\n");
  struct Flags {
    app::ScanPatternOptions pattern;
    std::vector<std::string> sets;
    bool list = false;
  };
  auto f = std::make_shared<Flags>();
  app::ScanPatternOptions& o = f->pattern;
  app.add_option("--preset", o.preset,
                 "sensor preset: avia (24,000 points per 0.1 s) or paper (12,000)")
      ->type_name("P");
  app.add_option("--frames", o.frames, "number of frames to write (default 1)")
      ->type_name("N")
      ->check(unnamed(CLI::Range(1, 100000)));
  app.add_option("--out", o.out, "output file (written to a temporary name, then renamed)")
      ->type_name("F.csv");
  repeatable(app.add_option("--set", f->sets,
                            "override a sensor parameter (repeatable), e.g. --set "
                            "points_per_frame=6000")
                 ->type_name("key=value"));
  app.add_flag("--list-params", f->list, "print the parameter keys and exit");
  return [f] {
    if (f->list) {
      for (const auto& k : app::sensor_keys()) std::cout << k << "\n";
      return 0;
    }
    app::ScanPatternOptions& o = f->pattern;
    if (o.out.empty()) throw UsageError("missing --out F.csv");
    o.settings = key_values(f->sets, "set");
    app::ScanPatternResult r;
    try {
      r = app::write_scan_pattern(o);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());  // a bad --preset or --set
    }
    std::cout << "wrote " << r.samples << " samples (" << o.frames << " frames of "
              << r.frame_period << " s, preset " << r.preset << ") to " << o.out << "\n";
    return 0;
  };
}

const Command kScanPattern("scan-pattern", "write the LiDAR scan pattern as a Livox-layout CSV",
                           setup);

}  // namespace
}  // namespace dynobs::cli
