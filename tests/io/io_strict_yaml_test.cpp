// Strict configuration files (issue 13, item 2): a duplicate key, an anchor or alias (the alias
// bomb), a second document, a number narrowed or truncated on its way into a field — each is an
// error naming the file, the line and the key, never a silent first-or-last-wins or wrap-around.
#include <gtest/gtest.h>

#include <chrono>

#include "dynobs/io/params_file.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scenario.hpp"
#include "temp_dir.hpp"

using dynobs::io::ConfigError;

namespace {

const std::string kScene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/table2_world.xml";

/// A valid scenario with `extra` appended at the top level (and `actor` as the actor's keys).
std::string scenario(const std::string& extra, const std::string& actor = "") {
  return "name: t\nscene: " + kScene +
         "\nduration: 3\ndrone:\n  path: [[0, 0], [5, 0]]\nactors:\n  - type: pedestrian\n" +
         actor + "    motion: {type: waypoints, points: [[0, 2], [3, 2]], speed: 1.5}\n" + extra;
}

/// The error of loading `text` as a scenario ("" if it loads).
std::string scenario_error(const std::string& text) {
  const dynobs::test::TempDir dir("scenario");
  dynobs::test::write_text(dir.file("s.yaml"), text);
  return dynobs::test::error_of([&] { dynobs::io::load_scenario(dir.file("s.yaml")); });
}

/// The error of applying `text` as a --params file ("" if it applies).
std::string params_error(const std::string& text) {
  const dynobs::test::TempDir dir("params");
  dynobs::test::write_text(dir.file("p.yaml"), text);
  dynobs::PipelineConfig c;
  return dynobs::test::error_of([&] { dynobs::io::apply_params_file(c, dir.file("p.yaml")); });
}

}  // namespace

TEST(IoStrictYaml, ADuplicateKeyIsAnErrorNamingBothLines) {
  EXPECT_EQ(scenario_error(scenario("")), "");
  std::string e = scenario_error(scenario("duration: 4\n"));
  EXPECT_NE(e.find("s.yaml:9: duration: duplicate key (first on line 3)"), std::string::npos) << e;
  e = scenario_error(scenario("", "    height: 1.7\n    height: 1.8\n"));
  EXPECT_NE(e.find("s.yaml:9: actors[0].height: duplicate key (first on line 8)"),
            std::string::npos)
      << e;
  e = scenario_error(scenario("perception:\n  dbscan: {eps: 0.3, eps: 0.4}\n"));
  EXPECT_NE(e.find("perception.dbscan.eps: duplicate key"), std::string::npos) << e;
  // The same parameter reached twice, once nested and once dotted.
  e = params_error("dbscan: {eps: 0.3}\ndbscan.eps: 0.4\n");
  EXPECT_NE(e.find("p.yaml:2: dbscan.eps: duplicate key (also set at "), std::string::npos) << e;
  EXPECT_NE(e.find("p.yaml:1: dbscan.eps"), std::string::npos) << e;
  e = params_error("tracker:\n  t_d: 1\ntracker:\n  gate: 2\n");
  EXPECT_NE(e.find("p.yaml:3: tracker: duplicate key"), std::string::npos) << e;
}

TEST(IoStrictYaml, AnchorsAndAliasesAreRefusedSoAnAliasBombCannotExpand) {
  // Nine levels of nine aliases: 9^9 = 387 million scalars if expanded.
  std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    bomb += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) bomb += (k ? ", *l" : "*l") + std::to_string(i - 1);
    bomb += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::string e = params_error(bomb);
  EXPECT_NE(e.find("p.yaml:1: YAML anchors and aliases"), std::string::npos) << e;
  e = scenario_error(scenario("perception:\n  x: &a {eps: 1}\n  dbscan: *a\n"));
  EXPECT_NE(e.find("anchors and aliases"), std::string::npos) << e;
  e = scenario_error(scenario("sensor:\n  set: &s {range_noise_sigma: 0.01}\n"));
  EXPECT_NE(e.find("anchors and aliases"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(IoStrictYaml, ASecondDocumentAndANonTextKeyAreErrors) {
  std::string e = scenario_error(scenario("---\nduration: 9\n"));
  EXPECT_NE(e.find("more than one YAML document"), std::string::npos) << e;
  e = params_error("? [a, b]\n: 1\n");
  EXPECT_NE(e.find("p.yaml:1: top level: expected a plain key"), std::string::npos) << e;
}

TEST(IoStrictYaml, NumbersAreNeverNarrowedOrTruncated) {
  struct Case {
    std::string text, expect;
  };
  for (const Case& c : std::vector<Case>{
           {scenario("", "    id: 4294967297\n"),
            "s.yaml:8: actors[0].id: expected an integer in [1, 2147483647]"},
           {scenario("", "    id: 1.5\n"), "actors[0].id: expected an integer"},
           {scenario("", "    id: 0\n"), "actors[0].id: expected an integer in [1,"},
           {scenario("seed: -1\n"), "s.yaml:9: seed: expected an integer in [0, 9e+15]"},
           {scenario("seed: 1.5\n"), "seed: expected an integer"},
           {scenario("scoring: {min_visible_points: 5e12}\n"), "scoring.min_visible_points"},
           {scenario("scoring: {min_visible_points: 1.5}\n"), "scoring.min_visible_points"},
           {scenario("regression: {seed: -1}\n"), "regression.seed: expected an integer in [0,"},
           {scenario("regression: {dynamic_reports_max: 2.5}\n"), "regression.dynamic_reports_max"},
           {scenario("perception: {dbscan: {min_pts: 4294967300}}\n"), "perception.dbscan.min_pts"},
           {scenario("duration: 3x\n"), "duration"},
       }) {
    SCOPED_TRACE(c.text);
    const std::string e = scenario_error(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << e;
  }
}

TEST(IoStrictYaml, ATypoInARegressionKeyIsAnError) {
  const std::string e = scenario_error(scenario("regression: {mota_minn: 0.5}\n"));
  EXPECT_NE(e.find("s.yaml:9: unknown key 'regression.mota_minn'"), std::string::npos) << e;
}

TEST(IoStrictYaml, MetaYamlIsReadStrictly) {
  const dynobs::test::TempDir dir;
  dynobs::test::write_text(dir.file("meta.yaml"), "seed: 1\nscenario: a\nseed: 2\n");
  std::string e = dynobs::test::error_of([&] { dynobs::io::read_meta(dir.file("meta.yaml")); });
  EXPECT_NE(e.find("meta.yaml:3: seed: duplicate key"), std::string::npos) << e;
  dynobs::test::write_text(dir.file("meta.yaml"), "a: &x 1\nb: *x\n");
  e = dynobs::test::error_of([&] { dynobs::io::read_meta(dir.file("meta.yaml")); });
  EXPECT_NE(e.find("anchors and aliases"), std::string::npos) << e;
  dynobs::test::write_text(dir.file("meta.yaml"), "");
  EXPECT_TRUE(dynobs::io::read_meta(dir.file("meta.yaml")).empty());
}

TEST(IoStrictYaml, AScenarioNameThatWouldBreakACsvCellIsAnError) {
  // A comma or a newline in the name broke table2.csv.
  for (const char* name : {"name: \"a,b\"\n", "name: \"a\\nb\"\n", "name: \"\"\n"}) {
    SCOPED_TRACE(name);
    const std::string e = scenario_error(name + scenario("").substr(8));  // replaces "name: t\n"
    EXPECT_NE(e.find(": name: expected a"), std::string::npos) << e;
  }
}
