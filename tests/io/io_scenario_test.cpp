// Scenario files: every shipped scenario loads; bad files give errors naming file, line and key;
// --set overrides are typed, validated with the whole scenario, and keep the file's meaning.
#include <gtest/gtest.h>

#include <filesystem>

#include "dynobs/io/scenario.hpp"
#include "dynobs/sim/clearance.hpp"
#include "dynobs/sim/world.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::io::ConfigError;
using dynobs::io::load_scenario;
using dynobs::io::set_scenario_value;

namespace {

const std::string kRoot = DYNOBS_SOURCE_DIR;

/// Writes `text` as a scenario file in this test's directory and returns its path.
std::string write_scenario(const dynobs::test::TempDir& dir, const std::string& name,
                           const std::string& text) {
  dynobs::test::write_text(dir.file(name), text);
  return dir.file(name);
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
  const dynobs::test::TempDir dir;
  const std::string path = write_scenario(dir, "s_bad.yaml", text);
  try {
    load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoScenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const auto s = load_scenario(e.path().string());
    EXPECT_FALSE(s.sim.drone.path.empty());
    EXPECT_TRUE(fs::exists(s.sim.scene));
    EXPECT_FALSE(s.regression.empty());
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(IoScenario, ShippedScenariosKeepTheirActorsOutOfTheScenesObstacles) {
  // The world refuses an actor whose route enters a fixed geom (test_clearance.cpp); random walks
  // depend on the seed, so each scenario is built for the tuning, report and held-out seeds.
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    auto s = load_scenario(e.path().string());
    for (int seed = 1; seed <= 15; ++seed) {
      SCOPED_TRACE(e.path().filename().string() + " seed " + std::to_string(seed));
      s.sim.seed = static_cast<std::uint64_t>(seed);
      EXPECT_NO_THROW(dynobs::sim::World world(s.sim));
    }
  }
}

TEST(IoScenario, ShippedScenariosKeepTheirActorsApart) {
  // Routes given as they are may not run through each other (the world refuses them, tested in
  // test_clearance.cpp); random walks keep out of the way of every route built before them. On
  // seeds 1-15 of every shipped scenario no two actors ever overlap (crowd seed 8 had 54 frames of
  // walkers inside each other before random walks kept apart).
  int pairs = 0;
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    auto s = load_scenario(e.path().string());
    for (int seed = 1; seed <= 15; ++seed) {
      SCOPED_TRACE(e.path().filename().string() + " seed " + std::to_string(seed));
      s.sim.seed = static_cast<std::uint64_t>(seed);
      const dynobs::sim::World world(s.sim);
      const auto& actors = world.actors();
      for (std::size_t i = 0; i < actors.size(); ++i) {
        for (std::size_t j = i + 1; j < actors.size(); ++j) {
          ++pairs;
          const auto clash = dynobs::sim::first_clash(actors[i], actors[j], s.sim.duration);
          EXPECT_FALSE(clash.has_value()) << "actors " << actors[i].spec().id << " and "
                                          << actors[j].spec().id << " at t = " << clash->t;
        }
      }
    }
  }
  EXPECT_GT(pairs, 500);
}

TEST(IoScenario, GoodFileParsesValues) {
  const dynobs::test::TempDir dir;
  const auto s = load_scenario(write_scenario(dir, "good1.yaml", kGood));
  EXPECT_EQ(s.name(), "t");
  EXPECT_DOUBLE_EQ(s.sim.duration, 3.0);
  ASSERT_EQ(s.sim.actors.size(), 1u);
  EXPECT_EQ(s.sim.actors[0].id, 1);
  EXPECT_DOUBLE_EQ(s.sim.actors[0].motion.speed, 1.5);
  ASSERT_EQ(s.sim.drone.path.size(), 2u);
  EXPECT_DOUBLE_EQ(s.sim.drone.path[1].z(), s.sim.drone.altitude);
  EXPECT_EQ(s.sim.lidar.preset, "paper");  // no sensor: section: the paper's sensor
  EXPECT_TRUE(s.regression.empty());
}

TEST(IoScenario, UnknownKeyNamesFileLineAndKey) {
  std::string text = kGood;
  text.replace(text.find("speed: 1.5"), 10, "spead: 1.5");
  const std::string err = error_of(text);
  EXPECT_NE(err.find("_bad.yaml:8:"), std::string::npos) << err;
  EXPECT_NE(err.find("actors[0].motion.spead"), std::string::npos) << err;
}

TEST(IoScenario, WrongTypeIsAnError) {
  std::string text = kGood;
  text.replace(text.find("duration: 3"), 11, "duration: long");
  const std::string err = error_of(text);
  EXPECT_NE(err.find("_bad.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("duration"), std::string::npos) << err;
  EXPECT_NE(err.find("expected a number"), std::string::npos) << err;
}

TEST(IoScenario, ImpossibleValuesAreErrors) {
  std::string neg = kGood;
  neg.replace(neg.find("speed: 1.5"), 10, "speed: -2");
  EXPECT_NE(error_of(neg).find("out of range"), std::string::npos) << error_of(neg);
  const std::string zero_dt = kGood + "timestep: 0\n";
  EXPECT_NE(error_of(zero_dt).find("timestep"), std::string::npos) << error_of(zero_dt);
}

TEST(IoScenario, MissingFilesAreErrors) {
  EXPECT_THROW(load_scenario("/nonexistent/x.yaml"), ConfigError);
  std::string text = kGood;
  text.replace(text.find(kRoot + "/scenes/table2_world.xml"),
               (kRoot + "/scenes/table2_world.xml").size(), "nowhere.xml");
  EXPECT_NE(error_of(text).find("does not exist"), std::string::npos) << error_of(text);
}

TEST(IoScenario, SyntaxErrorNamesLine) {
  const std::string err = error_of("name: x\nduration: [1, 2\n");
  EXPECT_NE(err.find("_bad.yaml:"), std::string::npos) << err;
  EXPECT_NE(err.find("syntax"), std::string::npos) << err;
}

TEST(IoScenario, SetValueOverrides) {
  const dynobs::test::TempDir dir;
  auto s = load_scenario(write_scenario(dir, "good2.yaml", kGood));
  set_scenario_value(s, "seed", "7");
  set_scenario_value(s, "drone.speed", "2");
  set_scenario_value(s, "drone.altitude", "3");
  EXPECT_EQ(s.sim.seed, 7u);
  EXPECT_DOUBLE_EQ(s.sim.drone.speed, 2.0);
  EXPECT_DOUBLE_EQ(s.sim.drone.path[0].z(), 3.0);
  EXPECT_THROW(set_scenario_value(s, "nonsense", "1"), ConfigError);
  EXPECT_THROW(set_scenario_value(s, "duration", "-1"), ConfigError);
  EXPECT_THROW(set_scenario_value(s, "seed", "1.5"), ConfigError);
  EXPECT_THROW(set_scenario_value(s, "perception.dbscan.eps", "big"), ConfigError);
  EXPECT_EQ(s.sim.seed, 7u);  // refused overrides leave the scenario as it was
  try {
    set_scenario_value(s, "duration", "-1");
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "--set duration=-1: expected a number in [0.1, 36000]");
  }
}

TEST(IoScenario, TheSensorPresetKeepsExplicitFieldsAndThePerceptionFollowsTheSensor) {
  const dynobs::test::TempDir dir;
  auto s = load_scenario(write_scenario(
      dir, "sensor.yaml",
      kGood + "sensor: {preset: paper, set: {range_noise_sigma: 0.01, max_range: 10}}\n" +
          "perception: {motion: {fov_h_deg: 60}}\n"));
  EXPECT_EQ(s.sim.lidar.points_per_frame, 12000);
  EXPECT_DOUBLE_EQ(s.perception.motion.max_range, 10.0);  // follows the sensor
  EXPECT_DOUBLE_EQ(s.perception.motion.fov_h_deg, 60.0);  // given explicitly
  set_scenario_value(s, "sensor.preset", "avia");
  EXPECT_EQ(s.sim.lidar.preset, "avia");
  EXPECT_EQ(s.sim.lidar.points_per_frame, 24000);
  EXPECT_DOUBLE_EQ(s.sim.lidar.range_noise_sigma, 0.01);  // kept across the preset change
  EXPECT_DOUBLE_EQ(s.sim.lidar.max_range, 10.0);
  set_scenario_value(s, "sensor.fov_h_deg", "50");
  set_scenario_value(s, "sensor.fov_v_deg", "40");
  EXPECT_DOUBLE_EQ(s.perception.motion.fov_v_deg, 40.0);
  EXPECT_DOUBLE_EQ(s.perception.motion.fov_h_deg, 60.0);
}

TEST(IoScenario, CrossFieldChecksFailAtLoadNotAtRunTime) {
  // A frame period that is no whole number of time steps, and perception ranges that contradict
  // each other: both are errors of the file, found when it is read.
  std::string e = error_of(kGood + "timestep: 0.003\n");
  EXPECT_NE(e.find("whole number of physics steps"), std::string::npos) << e;
  e = error_of(kGood + "perception: {motion: {min_range: 5, max_range: 4}}\n");
  EXPECT_NE(e.find("motion.max_range"), std::string::npos) << e;
  e = error_of(kGood + "regression: {mota_mni: 0.5}\n");
  EXPECT_NE(e.find("regression.mota_mni"), std::string::npos) << e;
}

TEST(IoScenario, APatternFileReplacesTheRosette) {
  const dynobs::test::TempDir dir;
  auto s = load_scenario(write_scenario(dir, "p.yaml", kGood));
  EXPECT_FALSE(s.sim.pattern);
  dynobs::test::write_text(dir.file("p.csv"), "Time/s,Azimuth/deg,Zenith/deg\n0,5,90\n0.5,-5,90\n");
  set_scenario_value(s, "sensor.pattern_csv", dir.file("p.csv"));
  ASSERT_TRUE(s.sim.pattern);
  EXPECT_NEAR(s.sim.pattern->sample(3).az * 180 / M_PI, -5.0, 1e-12);  // row 1, second cycle
  EXPECT_NEAR(s.sim.pattern->sample(3).t, 1.5, 1e-12);
  const std::string e = dynobs::test::error_of(
      [&] { set_scenario_value(s, "sensor.pattern_csv", dir.file("missing.csv")); });
  EXPECT_NE(e.find("missing.csv"), std::string::npos) << e;
}
