// dynobs perceive DIR --out tracks.csv: the perception pipeline on a recording directory.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/perceive.hpp"

namespace dynobs::cli {
namespace {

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
  const PipelineConfig cfg =
      app::perception_config(args.get("params"), args.key_values("param"), args.get("method"));
  if (args.has("list-params")) {
    for (const auto& [k, v] : app::perception_params(cfg)) std::cout << k << " = " << v << "\n";
    return 0;
  }
  app::PerceiveOptions o;
  o.recording = args.positional(0, "DIR (a recording directory)");
  if (!args.has("out")) throw UsageError("--out tracks.csv is required");
  o.tracks_csv = args.get("out");
  o.labels_dir = args.get("labels");
  o.stages_dir = args.get("dump-stages");
  o.config = cfg;
  o.progress = !args.has("quiet");
  app::perceive_recording(o);
  return 0;
}

const Command kPerceive("perceive", "run the perception pipeline on a recording directory",
                        run_perceive);

}  // namespace
}  // namespace dynobs::cli
