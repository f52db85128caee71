// table2.md / table3.md: every row of a table has as many cells as its header.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "dynobs/app/experiment.hpp"

namespace {

// The number of cells of a Markdown table row "| a | b |".
int cells(const std::string& row) {
  int bars = 0;
  for (char c : row) bars += c == '|';
  return bars - 1;
}

void expect_rectangular_tables(const std::string& md) {
  std::istringstream in(md);
  std::string line;
  int header = -1, rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      header = -1;
      continue;
    }
    if (header < 0) {
      header = cells(line);
      continue;
    }
    ++rows;
    EXPECT_EQ(cells(line), header) << line;
  }
  EXPECT_GT(rows, 2) << md;
}

dynobs::app::ExperimentResult result(const std::string& name) {
  dynobs::app::ExperimentResult r;
  r.options.name = name;
  r.options.seeds = 2;
  r.options.scenarios = {"s"};
  for (const char* m : {"paper", "baseline-nn"}) {
    dynobs::app::ExperimentCell c;
    c.scenario = "s";
    c.method = m;
    c.runs.resize(2);
    r.cells.push_back(c);
  }
  return r;
}

}  // namespace

TEST(AppExperiment, Table2AndTable3RowsHaveTheHeadersCellCount) {
  expect_rectangular_tables(dynobs::app::experiment_markdown(result("table2")));
  expect_rectangular_tables(dynobs::app::experiment_markdown(result("table3")));
}

namespace {

dynobs::app::RunResult run_with_mota(std::uint64_t seed, double mota) {
  dynobs::app::RunResult r;
  r.seed = seed;
  r.report.mot.mota = mota;
  return r;
}

}  // namespace

// The margin is taken seed by seed: two methods whose MOTA both swing by ±10 points from seed to
// seed, one always 2 points above the other, differ by 2 ± 0, not by 2 ± 14.
TEST(AppExperiment, MarginsPairRunsBySeedNotByOrder) {
  dynobs::app::ExperimentResult r;
  r.options.name = "table2";
  dynobs::app::ExperimentCell a, b, stat;
  a.scenario = b.scenario = "s";
  a.method = "dynobs";
  b.method = "paper";
  a.runs = {run_with_mota(1, 0.92), run_with_mota(2, 0.72), run_with_mota(3, 0.82),
            run_with_mota(4, 0.90)};
  // Other order, seed 4 missing, seed 5 only here.
  b.runs = {run_with_mota(3, 0.80), run_with_mota(5, 0.10), run_with_mota(1, 0.90),
            run_with_mota(2, 0.70)};
  stat.scenario = "static";
  stat.method = "paper";
  stat.runs = {run_with_mota(1, std::nan(""))};
  dynobs::app::ExperimentCell stat_dyn = stat;
  stat_dyn.method = "dynobs";
  r.cells = {a, b, stat_dyn, stat};
  const auto m = dynobs::app::paired_margins(r, "dynobs");
  ASSERT_EQ(m.size(), 1u);  // the static scene (no finite MOTA) has no margin
  EXPECT_EQ(m[0].scenario, "s");
  EXPECT_EQ(m[0].method, "paper");
  EXPECT_EQ(m[0].difference.n, 3);
  EXPECT_NEAR(m[0].difference.mean, 0.02, 1e-12);
  EXPECT_NEAR(m[0].difference.std, 0.0, 1e-12);
  EXPECT_EQ(m[0].wins, 3);
  // Each method's own spread over those seeds is 10 points: the unpaired reading would call the
  // lead chance.
  EXPECT_NEAR(dynobs::app::mean_std({0.92, 0.72, 0.82}).std, 0.1, 1e-12);

  // A seed lost counts against the wins, and the spread is the differences' sample std.
  r.cells[1].runs[0] = run_with_mota(3, 0.85);  // dynobs 0.82 < 0.85 on seed 3
  const auto m2 = dynobs::app::paired_margins(r, "dynobs");
  ASSERT_EQ(m2.size(), 1u);
  EXPECT_EQ(m2[0].wins, 2);
  EXPECT_NEAR(m2[0].difference.mean, (0.02 + 0.02 - 0.03) / 3, 1e-12);
  const double mean = (0.02 + 0.02 - 0.03) / 3;
  const double var = (2 * (0.02 - mean) * (0.02 - mean) + (-0.03 - mean) * (-0.03 - mean)) / 2;
  EXPECT_NEAR(m2[0].difference.std, std::sqrt(var), 1e-12);

  const std::string md = dynobs::app::experiment_markdown(r);
  EXPECT_NE(md.find("| s | paper | 0.3 ± 2.9 | 2 of 3 |"), std::string::npos) << md;
  expect_rectangular_tables(md);
  // Without a dynobs cell there is nothing to compare against.
  EXPECT_TRUE(dynobs::app::paired_margins(r, "other").empty());
}
