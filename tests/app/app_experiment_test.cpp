// table2.md / table3.md: every row of a table has as many cells as its header.
#include <gtest/gtest.h>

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
