#include "dynobs/app/scan_pattern.hpp"

#include "dynobs/app/outputs.hpp"
#include "dynobs/io/scan_pattern_csv.hpp"
#include "dynobs/io/scenario.hpp"

namespace dynobs::app {

std::vector<std::string> sensor_keys() {
  return io::sensor_keys();
}

ScanPatternResult write_scan_pattern(const ScanPatternOptions& o) {
  io::Scenario sensor;
  io::set_sensor_value(sensor, "preset", o.preset);
  for (const auto& [k, v] : o.settings) io::set_sensor_value(sensor, k, v);
  OutputPlan().input("sensor.pattern_csv", sensor.pattern_csv).file("--out", o.out).check();
  const sim::LidarConfig& cfg = sensor.sim.lidar;
  const sim::ScanPattern pattern = sensor.pattern_csv.empty()
                                       ? sim::ScanPattern::rosette(cfg)
                                       : io::read_scan_pattern_csv(sensor.pattern_csv, cfg.lines);
  ScanPatternResult r;
  r.samples = pattern.first_at_or_after(static_cast<double>(o.frames) * cfg.frame_period);
  if (r.samples > io::kMaxScanPatternRows)
    throw std::invalid_argument("--frames " + std::to_string(o.frames) + ": " +
                                std::to_string(r.samples) + " samples, more than the " +
                                std::to_string(io::kMaxScanPatternRows) +
                                " rows a scan-pattern file may hold");
  r.frame_period = cfg.frame_period;
  r.preset = cfg.preset;
  io::write_scan_pattern_csv(o.out, pattern, r.samples);
  return r;
}

}  // namespace dynobs::app
