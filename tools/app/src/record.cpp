#include "dynobs/app/record.hpp"

#include <cstdio>

#include "dynobs/app/convert.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/sim/simulation.hpp"

namespace dynobs::app {

RecordResult record_scenario(const io::Scenario& scenario, const RecordOptions& options) {
  sim::Simulation simulation(scenario.sim, options.threads);
  io::RecordingWriter writer(options.out_dir);
  std::vector<io::GtRow> gt;
  Progress progress("sim " + scenario.name(), scenario.sim.duration, options.progress);
  sim::SimFrame frame;
  RecordResult result;
  while (simulation.next_frame(frame)) {
    writer.write_frame(frame.scan);
    result.points += static_cast<long>(frame.scan.points.size());
    for (auto& r : gt_rows(frame)) gt.push_back(std::move(r));
    progress.update(frame.end_time,
                    "frame " + std::to_string(frame.scan.index) + ", " +
                        std::to_string(static_cast<int>(frame.end_time / progress.elapsed())) +
                        "x real time");
  }
  writer.write_poses(simulation.sensor_poses());
  writer.write_gt(gt);
  writer.write_meta(recording_meta(scenario, simulation.lidar_config(), writer.dir()));
  writer.finish();
  result.frames = simulation.frames();
  char summary[160];
  std::snprintf(summary, sizeof summary, "%d frames, %ld points, %.1fx real time -> %s",
                result.frames, result.points, scenario.sim.duration / progress.elapsed(),
                options.out_dir.c_str());
  progress.finish(summary);
  return result;
}

}  // namespace dynobs::app
