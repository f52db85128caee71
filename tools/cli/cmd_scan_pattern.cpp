// dynobs scan-pattern --preset P --frames N --out F.csv: the LiDAR model's scan pattern as a CSV.
#include <cmath>
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/scan_pattern.hpp"

namespace dynobs::cli {
namespace {

int run_scan_pattern(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs scan-pattern --preset P --frames N --out F.csv [--set key=value]...\n\n"
      "Writes N frames of the simulated AVIA scan pattern in the layout of Livox's Gazebo plugin\n"
      "(Time/s,Azimuth/deg,Zenith/deg, Zenith = 90 deg - elevation) plus a `line` column.\n\n"
      "options:\n"
      "  --preset P        sensor preset: avia (24,000 points per 0.1 s) or paper (12,000)\n"
      "  --frames N        number of frames to write (default 1)\n"
      "  --out F.csv       output file (written to a temporary name, then renamed)\n"
      "  --set key=value   override a sensor parameter (repeatable), e.g. --set "
      "points_per_frame=6000\n"
      "  --list-params     print the parameter keys and exit\n");
  args.option("preset").option("frames").option("out").option("set").flag("list-params");
  if (!args.parse(argv)) return 0;
  if (args.has("list-params")) {
    for (const auto& k : app::sensor_keys()) std::cout << k << "\n";
    return 0;
  }
  if (!args.positionals().empty())
    throw UsageError("unexpected argument '" + args.positionals().front() + "'");
  if (!args.has("out")) throw UsageError("missing --out F.csv");
  app::ScanPatternOptions o;
  o.preset = args.get("preset", "avia");
  for (const auto& kv : args.all("set")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set expects key=value, got '" + kv + "'");
    o.settings.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  const long frames = args.get_int("frames", 1);
  if (frames < 1 || frames > 100000) throw UsageError("--frames expects an integer in [1, 100000]");
  o.frames = static_cast<int>(frames);
  o.out = args.get("out");
  app::ScanPatternResult r;
  try {
    r = app::write_scan_pattern(o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());  // a bad --preset or --set
  }
  std::cout << "wrote " << r.samples << " samples (" << frames << " frames of " << r.frame_period
            << " s, preset " << r.preset << ") to " << o.out << "\n";
  return 0;
}

const Command kScanPattern("scan-pattern", "write the LiDAR scan pattern as a Livox-layout CSV",
                           run_scan_pattern);

}  // namespace
}  // namespace dynobs::cli
