// Runs the installed pipeline on one small scan: a wall 5 m ahead, seen from a resting sensor.
#include <cstdio>
#include <dynobs/perception/pipeline.hpp>

int main() {
  dynobs::PipelineConfig config;
  dynobs::set_param(config, "dbscan.eps", "0.3");
  dynobs::Pipeline pipeline(config);
  dynobs::Trajectory poses;
  for (int k = 0; k <= 10; ++k) {
    dynobs::Pose p;
    p.t = 0.1 * k;
    poses.push(p);
  }
  dynobs::Scan scan;
  scan.stamp = 0.5;
  for (int i = 0; i < 400; ++i) {
    scan.points.emplace_back(5.f, -1.f + 0.005f * static_cast<float>(i), 0.5f);
    scan.time.push_back(0.0002f * static_cast<float>(i));
  }
  const dynobs::FrameResult r = pipeline.process(scan, poses);
  std::printf("consumer: %zu points kept, %zu clusters\n", r.cloud.size(), r.clusters.size());
  return r.cloud.empty() ? 1 : 0;
}
