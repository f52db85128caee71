// Inputs are never outputs (issue 13, item 1): every command refuses, before it starts, an output
// that is or lies inside one of its inputs, two outputs that are one path, and a non-empty output
// directory without --force — and with --force the new result replaces the old one whole (it is
// written under a temporary name and renamed), never mixed in.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::dynobs_cli;
using dynobs::test::read_text;

namespace {

fs::path tmp(const std::string& name) {
  return dynobs::test::scratch("outputs", name);
}

/// A 1 s recording, made once per test process.
const fs::path& recording() {
  static const fs::path dir = dynobs::test::recorded(tmp("rec"), "table2_cuboid", "1");
  return dir;
}

/// Every file of `dir` with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_text(e.path());
  return out;
}

}  // namespace

TEST(TrustOutputs, PerceiveNeverWritesIntoItsRecording) {
  const fs::path& rec = recording();
  const auto before = snapshot(rec);
  const std::string r = rec.string();
  for (const std::string& args :
       {"--out " + r + "/poses.txt", "--out " + r + "/gt.csv", "--out " + r + "/frames/000003.pcd",
        "--out " + tmp("t.csv").string() + " --labels " + r + "/frames",
        "--out " + tmp("t.csv").string() + " --dump-stages " + r,
        "--out " + r + "/../rec/frames.csv"}) {
    SCOPED_TRACE(args);
    const auto res = dynobs_cli("perceive " + r + " --quiet " + args);
    EXPECT_EQ(res.code, 1) << res.out;
    EXPECT_NE(res.out.find("refused"), std::string::npos) << res.out;
    EXPECT_NE(res.out.find("input DIR " + r), std::string::npos) << res.out;
  }
  EXPECT_EQ(snapshot(rec), before);
  // The recording still reads.
  const auto ok = dynobs_cli("perceive " + r + " --quiet --out " + tmp("t.csv").string());
  EXPECT_EQ(ok.code, 0) << ok.out;
}

TEST(TrustOutputs, ScoreNeverOverwritesItsInputs) {
  const fs::path& rec = recording();
  const std::string gt = (rec / "gt.csv").string(), tracks = tmp("tracks.csv").string();
  ASSERT_EQ(dynobs_cli("perceive " + rec.string() + " --quiet --out " + tracks).code, 0);
  const std::string gt_bytes = read_text(gt), tracks_bytes = read_text(tracks);
  for (const std::string& args :
       {"--json " + gt, "--series " + tracks, "--json " + tracks,
        "--json " + tmp("m.json").string() + " --series " + tmp("m.json").string()}) {
    SCOPED_TRACE(args);
    const auto res = dynobs_cli("score --quiet --gt " + gt + " --tracks " + tracks + " " + args);
    EXPECT_EQ(res.code, 1) << res.out;
    EXPECT_NE(res.out.find("refused"), std::string::npos) << res.out;
  }
  EXPECT_EQ(read_text(gt), gt_bytes);
  EXPECT_EQ(read_text(tracks), tracks_bytes);
  EXPECT_FALSE(fs::exists(tmp("m.json")));
}

TEST(TrustOutputs, RunRefusesOneFileForTwoOutputs) {
  const std::string f = tmp("F").string();
  const auto res = dynobs_cli("run table2_cuboid --duration 0.3 --quiet --size 64x48 --video " + f +
                              " --json " + f);
  EXPECT_EQ(res.code, 1) << res.out;
  EXPECT_NE(res.out.find("refused"), std::string::npos) << res.out;
  EXPECT_FALSE(fs::exists(f));
}

TEST(TrustOutputs, ANonEmptyOutDirNeedsForceAndIsThenReplacedNotMixed) {
  const fs::path d = tmp("longer");
  ASSERT_EQ(dynobs_cli("sim table2_cuboid --duration 1 --quiet --out " + d.string()).code, 0);
  ASSERT_TRUE(fs::exists(d / "frames/000009.pcd"));
  const auto before = snapshot(d);
  for (const char* cmd : {"run", "sim"}) {
    SCOPED_TRACE(cmd);
    const auto res =
        dynobs_cli(std::string(cmd) + " table2_cuboid --duration 0.3 --quiet --out " + d.string());
    EXPECT_EQ(res.code, 1) << res.out;
    EXPECT_NE(res.out.find("not empty"), std::string::npos) << res.out;
    EXPECT_NE(res.out.find("--force"), std::string::npos) << res.out;
  }
  EXPECT_EQ(snapshot(d), before);
  const auto res =
      dynobs_cli("run table2_cuboid --duration 0.3 --quiet --force --out " + d.string());
  ASSERT_EQ(res.code, 0) << res.out;
  EXPECT_TRUE(fs::exists(d / "frames/000002.pcd"));
  EXPECT_FALSE(fs::exists(d / "frames/000003.pcd"));             // the longer run's frames are gone
  for (const auto& e : fs::directory_iterator(d.parent_path()))  // no temporary left behind
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
  const auto p = dynobs_cli("perceive " + d.string() + " --quiet --out " + tmp("t2.csv").string());
  EXPECT_EQ(p.code, 0) << p.out;
  // A labels directory is an output directory too.
  fs::create_directories(tmp("labels"));
  dynobs::test::write_text((tmp("labels") / "old.pcd").string(), "old");
  const std::string perceive = "perceive " + d.string() + " --quiet --out " +
                               tmp("t3.csv").string() + " --labels " + tmp("labels").string();
  EXPECT_EQ(dynobs_cli(perceive).code, 1);
  ASSERT_EQ(dynobs_cli(perceive + " --force").code, 0);
  EXPECT_FALSE(fs::exists(tmp("labels") / "old.pcd"));
  EXPECT_TRUE(fs::exists(tmp("labels") / "000002.pcd"));
}

TEST(TrustOutputs, ForceNeverEmptiesADirectoryHoldingAnInput) {
  const fs::path d = tmp("holds_scenario");
  fs::create_directories(d);
  std::string yaml = read_text(fs::path(DYNOBS_SOURCE_DIR) / "scenarios/table2_cuboid.yaml");
  const auto at = yaml.find("scene: ");
  yaml.replace(at, yaml.find('\n', at) - at,
               std::string("scene: ") + DYNOBS_SOURCE_DIR + "/scenes/cuboid_world.xml");
  dynobs::test::write_text((d / "s.yaml").string(), yaml);
  const auto res = dynobs_cli("sim " + (d / "s.yaml").string() +
                              " --duration 0.2 --quiet --force " + "--out " + d.string());
  EXPECT_EQ(res.code, 1) << res.out;
  EXPECT_NE(res.out.find("lies inside this output directory"), std::string::npos) << res.out;
  EXPECT_TRUE(fs::exists(d / "s.yaml"));
}
