// Scenario files: every shipped scenario loads; bad files give errors naming file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dynobs/sim/scenario.hpp"
#include "dynobs/sim/yaml_reader.hpp"

namespace fs = std::filesystem;
using dynobs::sim::ConfigError;
using dynobs::sim::load_scenario;

namespace {

const std::string kRoot = DYNOBS_SOURCE_DIR;

/// Writes `text` as a scenario next to the shipped ones' scene folder and returns its path.
std::string write_scenario(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "dynobs_scenario_tests";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const std::string kGood =
    "name: t\n"
    "scene: " +
    kRoot +
    "/scenes/table2_world.xml\n"
    "duration: 3\n"
    "drone:\n"
    "  path: [[0, 0], [5, 0]]\n"
    "actors:\n"
    "  - type: pedestrian\n"
    "    motion: {type: waypoints, points: [[0, 2], [3, 2]], speed: 1.5}\n";

std::string error_of(const std::string& text) {
  // One file per test: ctest runs the tests of this suite in parallel processes.
  const std::string path = write_scenario(
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_bad.yaml",
      text);
  try {
    load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WorldScenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const auto s = load_scenario(e.path().string());
    EXPECT_FALSE(s.drone.path.empty());
    EXPECT_TRUE(fs::exists(s.scene));
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(WorldScenario, GoodFileParsesValues) {
  const auto s = load_scenario(write_scenario("good1.yaml", kGood));
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.duration, 3.0);
  ASSERT_EQ(s.actors.size(), 1u);
  EXPECT_EQ(s.actors[0].id, 1);
  EXPECT_DOUBLE_EQ(s.actors[0].motion.speed, 1.5);
  ASSERT_EQ(s.drone.path.size(), 2u);
  EXPECT_DOUBLE_EQ(s.drone.path[1].z(), s.drone.altitude);
}

TEST(WorldScenario, UnknownKeyNamesFileLineAndKey) {
  std::string text = kGood;
  text.replace(text.find("speed: 1.5"), 10, "spead: 1.5");
  const std::string err = error_of(text);
  EXPECT_NE(err.find("_bad.yaml:8:"), std::string::npos) << err;
  EXPECT_NE(err.find("actors[0].motion.spead"), std::string::npos) << err;
}

TEST(WorldScenario, WrongTypeIsAnError) {
  std::string text = kGood;
  text.replace(text.find("duration: 3"), 11, "duration: long");
  const std::string err = error_of(text);
  EXPECT_NE(err.find("_bad.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("duration"), std::string::npos) << err;
  EXPECT_NE(err.find("expected a number"), std::string::npos) << err;
}

TEST(WorldScenario, ImpossibleValuesAreErrors) {
  std::string neg = kGood;
  neg.replace(neg.find("speed: 1.5"), 10, "speed: -2");
  EXPECT_NE(error_of(neg).find("out of range"), std::string::npos) << error_of(neg);
  const std::string zero_dt = kGood + "timestep: 0\n";
  EXPECT_NE(error_of(zero_dt).find("timestep"), std::string::npos) << error_of(zero_dt);
}

TEST(WorldScenario, MissingFilesAreErrors) {
  EXPECT_THROW(load_scenario("/nonexistent/x.yaml"), ConfigError);
  std::string text = kGood;
  text.replace(text.find(kRoot + "/scenes/table2_world.xml"),
               (kRoot + "/scenes/table2_world.xml").size(), "nowhere.xml");
  EXPECT_NE(error_of(text).find("does not exist"), std::string::npos) << error_of(text);
}

TEST(WorldScenario, SyntaxErrorNamesLine) {
  const std::string err = error_of("name: x\nduration: [1, 2\n");
  EXPECT_NE(err.find("_bad.yaml:"), std::string::npos) << err;
  EXPECT_NE(err.find("syntax"), std::string::npos) << err;
}

TEST(WorldScenario, SetValueOverrides) {
  auto s = load_scenario(write_scenario("good2.yaml", kGood));
  dynobs::sim::set_scenario_value(s, "seed", "7");
  dynobs::sim::set_scenario_value(s, "drone.speed", "2");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.drone.speed, 2.0);
  EXPECT_THROW(dynobs::sim::set_scenario_value(s, "nonsense", "1"), ConfigError);
  EXPECT_THROW(dynobs::sim::set_scenario_value(s, "duration", "-1"), ConfigError);
}
