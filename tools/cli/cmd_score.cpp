// `dynobs score`: CLEAR MOT, motion errors and detection latency of a tracks.csv against gt.csv.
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
           "error of matched tracks). Only the columns needed are read, by header name.\n");
  struct Flags {
    app::ScoreOptions score;
    bool no_ignore = false, quiet = false;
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
  app.add_option("--max-dist", o.max_dist, "match threshold T on centre distance, m (default 1.0)")
      ->type_name("M")
      ->check(positive());
  app.add_option("--min-visible-points", o.min_visible_points,
                 "a moving actor is a GT object with >= K points (default 1)")
      ->type_name("K")
      ->check(unnamed(CLI::Range(0, 1000000000)));
  app.add_flag("--count-uncertain", o.count_uncertain,
               "tracks labelled uncertain count as hypotheses too");
  app.add_flag("--no-ignore-occluded", f->no_ignore,
               "unmatched tracks near occluded moving actors are false positives");
  app.add_option("--json", o.json, "write the metrics as JSON")->type_name("FILE");
  app.add_option("--series", o.series, "write per-match true/estimated speed (Figure 6) as CSV")
      ->type_name("FILE");
  app.add_flag("--quiet", f->quiet, "no table on stdout");
  app.add_flag("--strict", o.strict,
               "warnings are errors (no label column, track frames not in gt.csv, another "
               "scenario or seed in meta.yaml)");
  return [f] {
    f->score.ignore_near_occluded = !f->no_ignore;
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
