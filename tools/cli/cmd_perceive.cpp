// dynobs perceive DIR --out tracks.csv: the perception pipeline on a recording directory.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/perceive.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app,
           "usage: dynobs perceive DIR --out tracks.csv [--params P.yaml] [--param key=value]... "
           "[--method M]\n"
           "                       [--labels LABELDIR] [--dump-stages STAGEDIR] [--force] "
           "[--list-params] "
           "[--quiet]",
           "Runs the perception pipeline on a recording directory (dynobs sim's layout, or one "
           "converted from a\n"
           "real sensor: frames/NNNNNN.pcd with x y z [t line label], frames.csv or meta.yaml "
           "frame_period,\n"
           "poses.txt in TUM format) and writes the tracks.\n");
  struct Flags {
    app::PerceiveOptions perceive;
    std::string params_file, method, time_field, extrinsic;
    std::vector<std::string> params;
    bool list = false, quiet = false;
  };
  auto f = std::make_shared<Flags>();
  app.add_option("DIR", f->perceive.recording, "a recording directory")->type_name("");
  app.add_option("--out", f->perceive.tracks_csv,
                 "tracks.csv to write (frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz)")
      ->type_name("F");
  app.add_option("--labels", f->perceive.labels_dir,
                 "per-point labels per frame: DIR/NNNNNN.pcd (x y z label cluster [gt_label]); "
                 "label 0 ground, 1 static, 2 dynamic, 3 uncertain, 4 noise")
      ->type_name("DIR");
  app.add_option("--dump-stages", f->perceive.stages_dir,
                 "each stage's cloud per frame: _filtered, _ground, _clusters, _dynamic .pcd; "
                 "_dynamic holds the label and the raw point tests (tests: 1 Algorithm 2 judged, "
                 "2 moved; 4 free-space judged, 8 free)")
      ->type_name("DIR");
  app.add_option("--params", f->params_file,
                 "perception parameters (e.g. dbscan: {eps: 0.3}); see --list-params")
      ->type_name("F.yaml");
  repeatable(
      app.add_option("--param", f->params, "one parameter (applied after --params); repeatable")
          ->type_name("key=value"));
  app.add_option("--method", f->method, "paper | baseline-nn | baseline-centroid-kf | dynobs")
      ->type_name("M");
  app.add_option("--time-field", f->time_field,
                 "per-point time field and unit: NAME[:s|ms|us|ns], or none (default: the first "
                 "of t, time, timestamp, offset_time; unit inferred from its span)")
      ->type_name("NAME:UNIT");
  app.add_option("--extrinsic", f->extrinsic,
                 "the LiDAR's pose in the frame poses.txt is of (e.g. the IMU of LiDAR odometry): "
                 "tx,ty,tz,qx,qy,qz,qw (default: poses.txt holds LiDAR poses)")
      ->type_name("T");
  app.add_option("--max-extrapolation", f->perceive.poses.max_extrapolation,
                 "frames may reach this far (s) beyond the first and last pose, extrapolated at "
                 "constant velocity (default 0.1); frames beyond are skipped with a warning")
      ->type_name("S")
      ->check(unnamed(CLI::Range(0.0, 10.0)));
  app.add_flag("--keep-zero-points", f->perceive.read.keep_zero_points,
               "keep (0,0,0) points (default: dropped as no-return slots)");
  app.add_flag("--keep-noise", f->perceive.read.keep_noise,
               "keep points a Livox `tag` field flags as noise (default: dropped)");
  app.add_flag("--list-params", f->list,
               "print every parameter with its value as YAML (a --params file) and exit");
  app.add_flag("--force", f->perceive.force,
               "replace the contents of a non-empty --labels or --dump-stages DIR");
  app.add_flag("--quiet", f->quiet, "no progress line");
  return [f] {
    const PipelineConfig cfg =
        app::perception_config(f->params_file, key_values(f->params, "param"), f->method);
    if (f->list) {
      std::cout << app::perception_params_yaml(cfg);
      return 0;
    }
    if (f->perceive.recording.empty()) throw UsageError("missing DIR (a recording directory)");
    if (f->perceive.tracks_csv.empty()) throw UsageError("--out tracks.csv is required");
    f->perceive.config = cfg;
    f->perceive.params_file = f->params_file;
    f->perceive.progress = !f->quiet;
    try {
      if (!f->time_field.empty())
        f->perceive.read.time_field = app::parse_time_field(f->time_field);
      if (!f->extrinsic.empty()) f->perceive.poses.extrinsic = app::parse_extrinsic(f->extrinsic);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    app::perceive_recording(f->perceive);
    return 0;
  };
}

const Command kPerceive("perceive", "run the perception pipeline on a recording directory", setup);

}  // namespace
}  // namespace dynobs::cli
