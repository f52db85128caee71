#include "dynobs/app/record.hpp"

#include <cstdio>
#include <stdexcept>

#include "dynobs/app/convert.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/scenario_args.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/sim/simulation.hpp"

namespace dynobs::app {

RecordResult record_scenario(const io::Scenario& scenario, const RecordOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("sim: no recording directory to write");
  scenario_inputs(scenario).directory("--out", options.out_dir).prepare(options.force);
  sim::Simulation simulation = open_simulation(scenario, options.threads);
  StagedDirectory stage(options.out_dir);  // renamed into place when complete
  io::RecordingWriter writer(stage.path());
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
  stage.commit();
  result.frames = simulation.frames();
  char summary[160];
  std::snprintf(summary, sizeof summary, "%d frames, %ld points, %.1fx real time -> %s",
                result.frames, result.points, scenario.sim.duration / progress.elapsed(),
                options.out_dir.c_str());
  progress.finish(summary);
  return result;
}

}  // namespace dynobs::app
