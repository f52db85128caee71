// `dynobs score`: CLEAR MOT, motion errors and detection latency of a tracks.csv against gt.csv.
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dynobs/app/score.hpp"

namespace dynobs::cli {
namespace {

Action setup(CLI::App& app) {
  describe(app, "usage: dynobs score --gt gt.csv --tracks tracks.csv [options]",
           "Scores tracker output against ground truth with CLEAR MOT (the paper's Table 2: miss, "
           "false\n"
           "positive and mismatch rates, MOTA, MOTP) and motion errors (Table 3: position and "
           "velocity\n"
           "error of matched tracks). Only the columns needed are read, by header name.\n"
           "By default it scores as dynobs run does: T and K from the meta.yaml beside gt.csv (a "
           "recording or\n"
           "a run directory) or --meta, else T = 1 m and K = 5; unmatched dynamic tracks near "
           "occluded moving\n"
           "actors are excused. --motchallenge counts those as false positives, as py-motmetrics "
           "does on the\n"
           "same files.\n");
  struct Flags {
    app::ScoreOptions score;
    bool no_ignore = false, motchallenge = false, quiet = false;
    std::string meta;
  };
  auto f = std::make_shared<Flags>();
  app::ScoreOptions& o = f->score;
  app.add_option("--gt", o.gt_csv,
                 "ground truth (frame,time,id,class,moving,visible_points,x,y,z,...)")
      ->type_name("FILE")
      ->required();
  app.add_option("--tracks", o.tracks_csv, "tracks (frame,time,id,label,x,y,z,vx,vy,vz,...)")
      ->type_name("FILE")
      ->required();
  CLI::Option* max_dist =
      app.add_option("--max-dist", o.max_dist,
                     "match threshold T on centre distance, m (default: meta.yaml's, else 1.0)")
          ->type_name("M")
          ->check(positive());
  CLI::Option* min_points =
      app.add_option(
             "--min-visible-points", o.min_visible_points,
             "a moving actor is a GT object with >= K points (default: meta.yaml's, else 5)")
          ->type_name("K")
          ->check(unnamed(CLI::Range(0, 1000000000)));
  app.add_option("--meta", f->meta, "the run's meta.yaml (default: the one beside --gt)")
      ->type_name("FILE");
  app.add_flag("--motchallenge", f->motchallenge,
               "py-motmetrics' counting: no hypothesis is excused (= --no-ignore-occluded)");
  app.add_flag("--count-uncertain", o.count_uncertain,
               "tracks labelled uncertain count as hypotheses too");
  app.add_flag("--no-ignore-occluded", f->no_ignore,
               "unmatched tracks near occluded moving actors are false positives");
  app.add_option("--json", o.json, "write the metrics as JSON")->type_name("FILE");
  app.add_option("--series", o.series, "write per-match true/estimated speed (Figure 6) as CSV")
      ->type_name("FILE");
  app.add_option("--misses", o.misses,
                 "write every missed ground-truth object (frame, id, points, position) as CSV")
      ->type_name("FILE");
  app.add_flag("--quiet", f->quiet, "no table on stdout");
  app.add_flag("--strict", o.strict,
               "warnings are errors (no label column, track frames not in gt.csv, another "
               "scenario or seed in meta.yaml)");
  return [f, max_dist, min_points] {
    f->score.ignore_near_occluded = !(f->no_ignore || f->motchallenge);
    const std::string meta =
        !f->meta.empty()
            ? f->meta
            : (std::filesystem::path(f->score.gt_csv).parent_path() / "meta.yaml").string();
    if (!f->meta.empty() && !std::filesystem::exists(f->meta))
      throw UsageError("--meta " + f->meta + ": no such file");
    const std::string taken =
        app::scoring_from_meta(f->score, meta, max_dist->count() > 0, min_points->count() > 0);
    if (!taken.empty() && !f->quiet) std::cerr << "dynobs score: note: " << taken << "\n";
    const auto report = app::score_files(f->score, [](const std::string& w) {
      std::cerr << "dynobs score: warning: " << w << "\n";
    });
    if (!f->quiet) std::cout << app::report_text(report);
    return 0;
  };
}

const Command kScore("score", "score tracks.csv against gt.csv (CLEAR MOT, errors)", setup);

}  // namespace
}  // namespace dynobs::cli
