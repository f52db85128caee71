// `dynobs score`: CLEAR MOT, motion errors and detection latency of a tracks.csv against gt.csv.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "dynobs/app/score.hpp"

namespace {

const char* const kUsage =
    "usage: dynobs score --gt gt.csv --tracks tracks.csv [options]\n"
    "\n"
    "Scores tracker output against ground truth with CLEAR MOT (the paper's Table 2: miss, false\n"
    "positive and mismatch rates, MOTA, MOTP) and motion errors (Table 3: position and velocity\n"
    "error of matched tracks). Only the columns needed are read, by header name.\n"
    "\n"
    "options:\n"
    "  --gt FILE                  ground truth "
    "(frame,time,id,class,moving,visible_points,x,y,z,...)\n"
    "  --tracks FILE              tracks (frame,time,id,label,x,y,z,vx,vy,vz,...)\n"
    "  --max-dist M               match threshold T on centre distance, m (default 1.0)\n"
    "  --min-visible-points K     a moving actor is a GT object with >= K points (default 1)\n"
    "  --count-uncertain          tracks labelled uncertain count as hypotheses too\n"
    "  --no-ignore-occluded       unmatched tracks near occluded moving actors are false "
    "positives\n"
    "  --json FILE                write the metrics as JSON\n"
    "  --series FILE              write per-match true/estimated speed (Figure 6) as CSV\n"
    "  --quiet                    no table on stdout\n";

int run_score(const std::vector<std::string>& argv) {
  dynobs::cli::Args args(kUsage);
  args.option("gt").option("tracks").option("max-dist").option("min-visible-points");
  args.option("json").option("series");
  args.flag("count-uncertain").flag("no-ignore-occluded").flag("quiet");
  if (!args.parse(argv)) return 0;
  if (!args.positionals().empty())
    throw dynobs::cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  if (!args.has("gt")) throw dynobs::cli::UsageError("missing --gt FILE");
  if (!args.has("tracks")) throw dynobs::cli::UsageError("missing --tracks FILE");

  dynobs::app::ScoreOptions opt;
  opt.gt_csv = args.get("gt");
  opt.tracks_csv = args.get("tracks");
  opt.max_dist = args.get_double("max-dist", opt.max_dist);
  if (!(opt.max_dist > 0)) throw dynobs::cli::UsageError("--max-dist must be > 0");
  const long k = args.get_int("min-visible-points", opt.min_visible_points);
  if (k < 0 || k > 1000000000) throw dynobs::cli::UsageError("--min-visible-points must be >= 0");
  opt.min_visible_points = static_cast<int>(k);
  opt.count_uncertain = args.has("count-uncertain");
  opt.ignore_near_occluded = !args.has("no-ignore-occluded");
  opt.json = args.get("json");
  opt.series = args.get("series");
  const auto report = dynobs::app::score_files(opt);
  if (!args.has("quiet")) std::cout << dynobs::app::report_text(report);
  return 0;
}

const dynobs::cli::Command kScore("score", "score tracks.csv against gt.csv (CLEAR MOT, errors)",
                                  run_score);

}  // namespace
