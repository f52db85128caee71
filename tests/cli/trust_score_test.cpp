// Scoring refuses nonsense (issue 13, item 4): ground truth and tracks that share no frame are an
// error; a tracks.csv without labels, track frames missing from gt.csv and meta.yaml files of
// another scenario or seed are loud warnings, errors with --strict.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::dynobs_cli;
using dynobs::test::read_text;
using dynobs::test::write_text;

namespace {

fs::path tmp(const std::string& name) {
  return dynobs::test::scratch("score", name);
}

/// A 3 s run of table2_cuboid with seed `seed`, with gt.csv, tracks.csv and meta.yaml.
fs::path run_dir(int seed) {
  const fs::path d = tmp("run" + std::to_string(seed));
  if (!fs::exists(d)) {
    const auto r = dynobs_cli("run table2_cuboid --duration 3 --quiet --seed " +
                              std::to_string(seed) + " --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.out;
  }
  return d;
}

/// `csv` with every row changed by `edit` (the header passed as row 0).
std::string edit_rows(const std::string& csv,
                      std::string (*edit)(std::vector<std::string>, bool header)) {
  std::istringstream in(csv);
  std::string line, out;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    const std::string row = edit(cells, header);
    if (!row.empty()) out += row + "\n";  // "": the row is dropped
    header = false;
  }
  return out;
}

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s;
}

std::string score(const fs::path& gt, const fs::path& tracks, const std::string& extra = "") {
  return "score --quiet --gt " + gt.string() + " --tracks " + tracks.string() + extra;
}

}  // namespace

TEST(TrustScore, TracksThatShareNoFrameWithTheGroundTruthAreAnError) {
  const fs::path d = run_dir(1);
  ASSERT_TRUE(fs::exists(d / "tracks.csv"));
  const fs::path shifted = tmp("shifted.csv");
  write_text(shifted.string(),
             edit_rows(read_text(d / "tracks.csv"), [](std::vector<std::string> cells, bool h) {
               if (!h) cells[0] = std::to_string(1000 + std::stoi(cells[0]));
               return join(cells);
             }));
  const auto r = dynobs_cli(score(d / "gt.csv", shifted));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("shares no frame with"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(tracks at frames 10"), std::string::npos) << r.out;
  // The run's own tracks score without a word.
  const auto ok = dynobs_cli(score(d / "gt.csv", d / "tracks.csv"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(ok.out.find("warning"), std::string::npos) << ok.out;
}

TEST(TrustScore, NoLabelColumnIsAWarningAndAnErrorWithStrict) {
  const fs::path d = run_dir(1);
  const fs::path unlabelled = tmp("unlabelled.csv");
  write_text(unlabelled.string(),
             edit_rows(read_text(d / "tracks.csv"), [](std::vector<std::string> cells, bool) {
               cells.erase(cells.begin() + 3);  // frame,time,id,label,...
               return join(cells);
             }));
  auto r = dynobs_cli(score(d / "gt.csv", unlabelled));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: " + unlabelled.string() + ": no 'label' column"),
            std::string::npos)
      << r.out;
  r = dynobs_cli(score(d / "gt.csv", unlabelled, " --strict"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("(an error with --strict)"), std::string::npos) << r.out;
}

TEST(TrustScore, AnotherRunsTracksOrFramesMissingFromTheGroundTruthAreWarnings) {
  const fs::path a = run_dir(1), b = run_dir(2);
  auto r = dynobs_cli(score(a / "gt.csv", b / "tracks.csv"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("come from different runs: their meta.yaml seed is '1' and '2'"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(dynobs_cli(score(a / "gt.csv", b / "tracks.csv", " --strict")).code, 1);
  // Half the frames cut from gt.csv: the tracks there cannot be matched.
  const fs::path cut = tmp("cut_gt.csv");
  write_text(cut.string(),
             edit_rows(read_text(a / "gt.csv"), [](std::vector<std::string> cells, bool h) {
               return h || std::stoi(cells[0]) < 20 ? join(cells) : std::string("");
             }));
  r = dynobs_cli(score(cut, a / "tracks.csv"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("track rows at frames that"), std::string::npos) << r.out;
}
