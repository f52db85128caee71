// dynobs perceive DIR --out tracks.csv: the perception pipeline on a recording directory.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/progress.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/io/params_file.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace fs = std::filesystem;

namespace dynobs::cli {
namespace {

std::string frame_file(const std::string& dir, int frame, const char* what) {
  char name[64];
  std::snprintf(name, sizeof name, "/%06d_%s.pcd", frame, what);
  return dir + name;
}

void dump_stages(const std::string& dir, const FrameResult& r) {
  std::vector<std::int32_t> ground, cluster, label;
  for (std::size_t i = 0; i < r.cloud.size(); ++i) {
    ground.push_back(r.point_label[i] == PointLabel::Ground ? 1 : 0);
    cluster.push_back(r.cluster_id[i]);
    label.push_back(static_cast<std::int32_t>(r.point_label[i]));
  }
  io::write_pcd_labels(frame_file(dir, r.index, "filtered"), r.cloud, {});
  io::write_pcd_labels(frame_file(dir, r.index, "ground"), r.cloud, {{"ground", ground}});
  io::write_pcd_labels(frame_file(dir, r.index, "clusters"), r.cloud, {{"cluster", cluster}});
  io::write_pcd_labels(frame_file(dir, r.index, "dynamic"), r.cloud, {{"label", label}});
}

int run_perceive(const std::vector<std::string>& argv) {
  Args args(
      "usage: dynobs perceive DIR --out tracks.csv [--params P.yaml] [--param key=value]... "
      "[--method M]\n"
      "                       [--labels LABELDIR] [--dump-stages STAGEDIR] [--list-params] "
      "[--quiet]\n\n"
      "Runs the perception pipeline on a recording directory (dynobs sim's layout, or one "
      "converted from a\n"
      "real sensor: frames/NNNNNN.pcd with x y z [t line label], frames.csv or meta.yaml "
      "frame_period,\n"
      "poses.txt in TUM format) and writes the tracks.\n\n"
      "options:\n"
      "  --out F            tracks.csv to write "
      "(frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz)\n"
      "  --labels DIR       per-point labels per frame: DIR/NNNNNN.pcd (x y z label cluster "
      "[gt_label]);\n"
      "                     label 0 ground, 1 static, 2 dynamic, 3 uncertain, 4 noise\n"
      "  --dump-stages DIR  each stage's cloud per frame: _filtered, _ground, _clusters, _dynamic "
      ".pcd\n"
      "  --params F.yaml    perception parameters (e.g. dbscan: {eps: 0.3}); see --list-params\n"
      "  --param key=value  one parameter (applied after --params); repeatable\n"
      "  --method M         paper | baseline-nn | baseline-centroid-kf\n"
      "  --list-params      print every parameter with its value and exit\n"
      "  --quiet            no progress line\n");
  args.option("out")
      .option("labels")
      .option("dump-stages")
      .option("params")
      .option("param")
      .option("method")
      .flag("list-params")
      .flag("quiet");
  if (!args.parse(argv)) return 0;
  PipelineConfig cfg;
  if (args.has("params")) io::apply_params_file(cfg, args.get("params"));
  for (const auto& [k, v] : args.key_values("param")) set_param(cfg, k, v);
  if (args.has("method")) set_param(cfg, "method", args.get("method"));
  if (args.has("list-params")) {
    for (const auto& [k, v] : list_params(cfg)) std::cout << k << " = " << v << "\n";
    return 0;
  }
  const std::string dir = args.positional(0, "DIR (a recording directory)");
  if (!args.has("out")) throw UsageError("--out tracks.csv is required");
  const io::RecordingReader rec(dir);
  if (rec.size() == 0) throw std::runtime_error(dir + ": the recording has no frames");
  Trajectory trajectory;
  for (const auto& p : rec.poses()) {
    try {
      trajectory.push(p);
    } catch (const std::exception& e) {
      throw std::runtime_error(dir + "/poses.txt: " + e.what());
    }
  }
  for (const char* opt : {"labels", "dump-stages"})
    if (args.has(opt)) fs::create_directories(args.get(opt));
  const auto dropped = rec.dropped_frames();
  if (!dropped.empty())
    std::cerr << "dynobs perceive: note: " << dropped.size() << " dropped frame(s) in " << dir
              << " (first: " << dropped.front() << "); the pipeline bridges the gaps\n";

  Pipeline pipeline(cfg);
  std::vector<io::TrackRow> rows;
  std::vector<StageTimings> timings;
  app::Progress progress("perceive " + dir, static_cast<double>(rec.size()), !args.has("quiet"));
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const Scan scan = rec.frame(i);
    FrameResult r;
    try {
      r = pipeline.process(scan, trajectory);
    } catch (const std::exception& e) {
      throw std::runtime_error(io::frame_path(dir, scan.index) + ": " + e.what());
    }
    timings.push_back(r.timings);
    for (const auto& t : r.tracks) rows.push_back(io::TrackRow{scan.index, r.time, t});
    if (args.has("labels")) app::write_point_labels(args.get("labels"), r);
    if (args.has("dump-stages")) dump_stages(args.get("dump-stages"), r);
    progress.update(static_cast<double>(i + 1), "frame " + std::to_string(scan.index));
  }
  io::write_tracks(args.get("out"), rows);
  const auto t = app::summarize_timings(timings);
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu frames, %zu track rows, median %.2f ms/frame -> %s",
                rec.size(), rows.size(), t.median.total, args.get("out").c_str());
  progress.finish(summary);
  return 0;
}

const Command kPerceive("perceive", "run the perception pipeline on a recording directory",
                        run_perceive);

}  // namespace
}  // namespace dynobs::cli
