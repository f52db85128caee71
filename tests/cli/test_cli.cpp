// The dynobs executable end to end, as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "dynobs/io/pcd.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Result = dynobs::test::CliResult;

/// Runs `prefix` + BINARY + " " + args (stdout and stderr); `binary` defaults to the built one.
Result sh(const std::string& args, const std::string& binary = DYNOBS_BIN,
          const std::string& prefix = "") {
  return dynobs::test::dynobs_cli(args, prefix, binary);
}

using dynobs::test::read_text;

/// DIR/name inside this test's directory, not yet created.
fs::path tmp(const std::string& name) {
  return dynobs::test::scratch("cli", name);
}

/// A 1.5 s recording of the Table 2 scenario, made once per test process.
const fs::path& recording() {
  static const fs::path dir = dynobs::test::recorded(tmp("rec"), "table2_pedestrians", "1.5");
  return dir;
}

}  // namespace

TEST(Cli, EveryCommandHasHelp) {
  const auto top = sh("--help");
  EXPECT_EQ(top.code, 0);
  for (const char* cmd :
       {"sim", "perceive", "score", "run", "table2", "table3", "render", "view", "scan-pattern",
        "sweep", "sweep-task", "import", "export", "scenarios", "faults"}) {
    SCOPED_TRACE(cmd);
    EXPECT_NE(top.out.find(std::string("  ") + cmd + " "), std::string::npos) << top.out;
    const auto r = sh(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("usage: dynobs " + std::string(cmd)), std::string::npos) << r.out;
  }
  EXPECT_EQ(sh("frobnicate").code, 2);
  EXPECT_EQ(sh("sim --no-such-option x").code, 2);
  // dynobs help CMD is CMD's help; --version names the git revision.
  const auto help = sh("help run");
  EXPECT_EQ(help.code, 0);
  EXPECT_EQ(help.out, sh("run --help").out);
  EXPECT_EQ(sh("help frobnicate").code, 2);
  const auto version = sh("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("dynobs 0.1.0 (git ", 0), 0u) << version.out;
}

TEST(Cli, FlagsAreCheckedAndRepeatable) {
  // A repeated --set takes one value each time and leaves the positionals alone.
  const fs::path csv = tmp("p.csv");
  auto r = sh("scan-pattern --set points_per_frame=600 --out " + csv.string() +
              " --set lines=3 --frames 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 1200 samples"), std::string::npos) << r.out;
  r = sh("sim --set duration=0.2 table2_cuboid --quiet --set seed=3 --out " + tmp("rec").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(tmp("rec") / "frames/000001.pcd"));
  EXPECT_FALSE(fs::exists(tmp("rec") / "frames/000002.pcd"));
  // Values that are no number, out of range, or missing: exit code 2, naming the flag.
  for (const char* bad :
       {"run table2_cuboid --threads many", "table2 --seeds 3..1", "view table2_cuboid --speed 0",
        "score --gt a.csv", "scan-pattern --frames 0 --out x.csv"}) {
    SCOPED_TRACE(bad);
    r = sh(bad);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("--"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--help)"), std::string::npos) << r.out;
  }
}

TEST(Cli, ScenarioNamesResolveBesideTheBinaryAndOnTheScenarioPath) {
  // An installed layout: PREFIX/bin/dynobs finds PREFIX/share/dynobs/scenarios/NAME.yaml, whose
  // scene is ../scenes/...; the build tree's sources are nowhere on its way.
  const fs::path prefix = tmp("prefix"), share = prefix / "share/dynobs";
  fs::create_directories(prefix / "bin");
  fs::create_directories(share / "scenarios");
  fs::copy_file(DYNOBS_BIN, prefix / "bin/dynobs");
  fs::copy(fs::path(DYNOBS_SOURCE_DIR) / "scenes", share / "scenes");
  std::string yaml = read_text(fs::path(DYNOBS_SOURCE_DIR) / "scenarios/table2_cuboid.yaml");
  dynobs::test::write_text((share / "scenarios/installed.yaml").string(), yaml);
  auto r = sh("sim installed --duration 0.2 --quiet --out " + tmp("a").string(),
              (prefix / "bin/dynobs").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string meta = read_text(tmp("a") / "meta.yaml");
  // meta.yaml names it relative to the recording, and its numbers are plain YAML numbers.
  EXPECT_NE(meta.find("scenario_file: \"../prefix/share/dynobs/scenarios/installed.yaml\""),
            std::string::npos)
      << meta;
  EXPECT_NE(meta.find("\nseed: 1\n"), std::string::npos) << meta;
  EXPECT_NE(meta.find("\nframe_period: 0.1\n"), std::string::npos) << meta;
  EXPECT_NE(meta.find("\ndynobs_version: \"0.1.0\"\n"), std::string::npos) << meta;
  // $DYNOBS_SCENARIO_PATH comes first.
  const fs::path mine = tmp("mine");
  fs::create_directories(mine);
  const std::string scene = std::string("scene: ") + DYNOBS_SOURCE_DIR + "/scenes/cuboid_world.xml";
  yaml.replace(yaml.find("scene: "), yaml.find('\n', yaml.find("scene: ")) - yaml.find("scene: "),
               scene);
  dynobs::test::write_text((mine / "installed.yaml").string(), yaml);
  r = sh("sim installed --duration 0.2 --quiet --out " + tmp("b").string(),
         (prefix / "bin/dynobs").string(), "DYNOBS_SCENARIO_PATH=" + mine.string() + " ");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(read_text(tmp("b") / "meta.yaml").find("scenario_file: \"../mine/installed.yaml\""),
            std::string::npos);
  // dynobs scenarios lists what a name finds, the scenario path's first.
  r = sh("scenarios --paths", (prefix / "bin/dynobs").string(),
         "DYNOBS_SCENARIO_PATH=" + mine.string() + " ");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("installed  " + (mine / "installed.yaml").string() + "\n"),
            std::string::npos)
      << r.out;
  r = sh("scenarios");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("table2_pedestrians"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Table 2 / Figure 4a"), std::string::npos) << r.out;
  // An unknown name says where it was looked for.
  r = sh("sim nowhere --out " + tmp("c").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("share/dynobs/scenarios"), std::string::npos) << r.out;
}

TEST(Cli, SimWritesTheRecordingLayout) {
  const fs::path& d = recording();
  for (const char* f :
       {"frames.csv", "poses.txt", "gt.csv", "meta.yaml", "frames/000000.pcd", "frames/000014.pcd"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  EXPECT_FALSE(fs::exists(d / "frames/000015.pcd"));
  const std::string pcd = read_text(d / "frames/000000.pcd");
  EXPECT_EQ(pcd.rfind("# .PCD v0.7", 0), 0u);
  EXPECT_NE(pcd.find("FIELDS x y z t line label"), std::string::npos);
  EXPECT_NE(pcd.find("DATA binary"), std::string::npos);
  EXPECT_EQ(
      read_text(d / "gt.csv")
          .rfind("frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz",
                 0),
      0u);
  // TUM poses at every physics step: 1.5 s / 5 ms + the pose at t = 0.
  std::ifstream poses(d / "poses.txt");
  int n = 0;
  for (std::string line; std::getline(poses, line);)
    if (!line.empty() && line[0] != '#') ++n;
  EXPECT_EQ(n, 301);
}

TEST(Cli, SameSeedSameBytes) {
  const fs::path d2 = tmp("rec2");
  ASSERT_EQ(
      sh("sim table2_pedestrians --duration 1.5 --quiet --threads 2 --out " + d2.string()).code, 0);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(recording())) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), recording());
    EXPECT_EQ(read_text(e.path()), read_text(d2 / rel)) << rel;
    ++files;
  }
  EXPECT_GT(files, 15);
  const fs::path d3 = tmp("rec3");
  ASSERT_EQ(sh("sim table2_pedestrians --duration 1.5 --quiet --seed 9 --out " + d3.string()).code,
            0);
  EXPECT_NE(read_text(recording() / "frames/000003.pcd"), read_text(d3 / "frames/000003.pcd"));
}

TEST(Cli, PerceiveAndScoreARecording) {
  const fs::path out = tmp("perceive");
  fs::create_directories(out);
  const auto p =
      sh("perceive " + recording().string() + " --quiet --out " + (out / "tracks.csv").string() +
         " --labels " + (out / "labels").string() + " --dump-stages " + (out / "stages").string());
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_EQ(read_text(out / "tracks.csv")
                .rfind("frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz", 0),
            0u);
  EXPECT_TRUE(fs::exists(out / "labels/000010.pcd"));
  for (const char* s : {"filtered", "ground", "clusters", "dynamic"})
    EXPECT_TRUE(fs::exists(out / "stages" / (std::string("000010_") + s + ".pcd"))) << s;
  // The raw point tests are kept beside the object-level labels. By frame 10 Algorithm 2 judges
  // points of the walkers and some pass; the paper's method has no free-space test, dynobs does.
  const auto test_bits = [](const fs::path& file) {
    const dynobs::io::PcdCloud stage = dynobs::io::read_pcd_cloud(file.string());
    std::array<int, 4> bits{};
    const dynobs::io::PcdField* tests = stage.find("tests");
    if (tests == nullptr) return bits;
    for (double v : tests->values)
      for (std::size_t b = 0; b < 4; ++b) bits[b] += (static_cast<int>(v) >> b) & 1;
    return bits;
  };
  const std::array<int, 4> paper_bits = test_bits(out / "stages/000010_dynamic.pcd");
  EXPECT_GT(paper_bits[0], 0);
  EXPECT_GT(paper_bits[1], 0);
  EXPECT_EQ(paper_bits[2] + paper_bits[3], 0);
  ASSERT_EQ(sh("perceive " + recording().string() + " --quiet --method dynobs --out " +
               (out / "dynobs.csv").string() + " --dump-stages " + (out / "dynobs_stages").string())
                .code,
            0);
  const std::array<int, 4> dynobs_bits = test_bits(out / "dynobs_stages/000010_dynamic.pcd");
  for (std::size_t b = 0; b < 4; ++b) EXPECT_GT(dynobs_bits[b], 0) << "bit " << b;
  const auto s = sh("score --gt " + (recording() / "gt.csv").string() + " --tracks " +
                    (out / "tracks.csv").string() + " --json " + (out / "m.json").string());
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("MOTA"), std::string::npos) << s.out;
  const std::string json = read_text(out / "m.json");
  for (const char* k :
       {"\"mota\"", "\"motp\"", "\"miss_rate\"", "\"fp_rate\"", "\"mismatch_rate\"", "\"num_gt\"",
        "\"num_matches\"", "\"num_misses\"", "\"num_fp\"", "\"num_switches\""})
    EXPECT_NE(json.find(k), std::string::npos) << k;
  // The same tracks from the in-process run: perceive on a recording equals run.
  const fs::path run = tmp("run");
  ASSERT_EQ(sh("run table2_pedestrians --duration 1.5 --quiet --out " + run.string()).code, 0);
  EXPECT_EQ(read_text(run / "tracks.csv"), read_text(out / "tracks.csv"));
  // misses.csv lists the run's misses, one row each, and score --misses lists the same objects
  // (its times come from gt.csv and its distances from rounded track centres).
  const std::string misses = read_text(run / "misses.csv");
  ASSERT_EQ(misses.rfind("frame,time,gt_id,visible_points,x,y,z,gap,nearest\n", 0), 0u) << misses;
  const std::string metrics = read_text(run / "metrics.json");
  const auto at = metrics.find("\"num_misses\": ");
  ASSERT_NE(at, std::string::npos);
  const long num_misses = std::stol(metrics.substr(at + 14));
  EXPECT_GT(num_misses, 0);
  EXPECT_EQ(std::count(misses.begin(), misses.end(), '\n'), num_misses + 1);
  ASSERT_EQ(sh("score --quiet --gt " + (run / "gt.csv").string() + " --tracks " +
               (run / "tracks.csv").string() + " --misses " + (out / "misses.csv").string())
                .code,
            0);
  auto without_time_and_nearest = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string line, kept;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::istringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (i != 1 && i != 8) kept += cells[i] + ",";
      kept += "\n";
    }
    return kept;
  };
  EXPECT_EQ(without_time_and_nearest(read_text(out / "misses.csv")),
            without_time_and_nearest(misses));
  // dynobs score with its defaults scores as the run did (K and T from the run's meta.yaml).
  const auto again = sh("score --gt " + (run / "gt.csv").string() + " --tracks " +
                        (run / "tracks.csv").string() + " --json " + (out / "again.json").string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("K = 5 from"), std::string::npos) << again.out;
  auto mota_line = [](const std::string& json) {
    const auto at = json.find("\"mota\"");
    return at == std::string::npos ? std::string("none")
                                   : json.substr(at, json.find('\n', at) - at);
  };
  EXPECT_EQ(mota_line(read_text(out / "again.json")), mota_line(read_text(run / "metrics.json")));
}

// Issue 13: perceive on the recording that run --out wrote gives the run's very bytes: the same
// tracks.csv and every frame's labels. Frame 3 is stamped 3 * 0.1 = 0.30000000000000004 s, and
// with the times printed to 9 decimals its replay saw 0.3 s and one point more or fewer.
TEST(Cli, PerceiveOnARunsRecordingGivesTheRunsTracksAndLabels) {
  for (const std::string method : {"paper", "dynobs"}) {
    SCOPED_TRACE(method);
    const fs::path run = tmp("replay_run_" + method), out = tmp("replay_" + method);
    auto r = sh("run table2_pedestrians --duration 3 --quiet --method " + method + " --out " +
                run.string());
    ASSERT_EQ(r.code, 0) << r.out;
    fs::create_directories(out);
    r = sh("perceive " + run.string() + " --quiet --method " + method + " --out " +
           (out / "tracks.csv").string() + " --labels " + (out / "labels").string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(read_text(run / "tracks.csv"), read_text(out / "tracks.csv"));
    int frames = 0;
    for (const auto& e : fs::directory_iterator(run / "labels")) {
      const fs::path name = e.path().filename();
      ASSERT_TRUE(fs::exists(out / "labels" / name)) << name;
      // Binary PCDs: say which frame differs, not its bytes.
      EXPECT_TRUE(read_text(e.path()) == read_text(out / "labels" / name)) << name << " differs";
      ++frames;
    }
    EXPECT_EQ(frames, 30);
    EXPECT_EQ(std::distance(fs::directory_iterator(out / "labels"), fs::directory_iterator()),
              frames);
  }
}

TEST(Cli, ExportBagImportBagPerceiveGivesTheSameTracks) {
  const fs::path out = tmp("bag");
  fs::create_directories(out);
  const std::string rec = recording().string(), tracks = (out / "tracks.csv").string();
  ASSERT_EQ(sh("perceive " + rec + " --quiet --out " + tracks).code, 0);
  auto r = sh("export bag " + rec + " --quiet --tracks " + tracks + " --out " +
              (out / "rec.bag").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(frames map, lidar)"), std::string::npos) << r.out;
  r = sh("import bag " + (out / "rec.bag").string() + " --quiet --out " + (out / "in").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("from /dynobs/points"), std::string::npos) << r.out;
  ASSERT_EQ(
      sh("perceive " + (out / "in").string() + " --quiet --out " + (out / "again.csv").string())
          .code,
      0);
  EXPECT_EQ(read_text(out / "again.csv"), read_text(tracks));
  // Not a bag: exit 1 and the file named.
  r = sh("import bag " + tracks + " --quiet --out " + (out / "x").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("tracks.csv: cannot open as a ROS 1 bag"), std::string::npos) << r.out;
}

TEST(Cli, BadRecordingsGiveClearErrors) {
  // A truncated frame.
  const fs::path bad = tmp("bad_rec");
  fs::copy(recording(), bad, fs::copy_options::recursive);
  {
    const std::string pcd = read_text(bad / "frames/000004.pcd");
    std::ofstream(bad / "frames/000004.pcd", std::ios::binary) << pcd.substr(0, pcd.size() / 2);
  }
  auto r = sh("perceive " + bad.string() + " --quiet --out " + tmp("bad_t.csv").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("000004.pcd"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp("bad_t.csv")));  // nothing half-written
  // Poses that stop before the frames do.
  const fs::path short_poses = tmp("short_poses");
  fs::copy(recording(), short_poses, fs::copy_options::recursive);
  {
    std::ifstream in(short_poses / "poses.txt");
    std::string text, line;
    for (int i = 0; i < 120 && std::getline(in, line); ++i) text += line + "\n";
    in.close();
    std::ofstream(short_poses / "poses.txt") << text;
  }
  // Frames past the poses are skipped with a warning (not fatal); poses on another clock are.
  // (The outputs lie outside the recording: an output inside an input is refused.)
  r = sh("perceive " + short_poses.string() + " --quiet --out " + tmp("short_t.csv").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("were skipped (poses.txt covers [0.000000, 0.59"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(tmp("short_t.csv")));
  { std::ofstream(short_poses / "poses.txt") << "1000 0 0 0 0 0 0 1\n1001 0 0 0 0 0 0 1\n"; }
  r = sh("perceive " + short_poses.string() + " --quiet --out " + tmp("short_t2.csv").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("no frame lies within the poses"), std::string::npos) << r.out;
  // Missing directory, and a header of the wrong layout.
  r = sh("perceive /nonexistent/rec --out /tmp/x.csv");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("/nonexistent/rec"), std::string::npos) << r.out;
  const fs::path hdr = tmp("bad_header");
  fs::copy(recording(), hdr, fs::copy_options::recursive);
  std::ofstream(hdr / "frames.csv") << "index,when\n0,0.0\n";
  r = sh("perceive " + hdr.string() + " --quiet --out " + tmp("hdr_t.csv").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("frames.csv"), std::string::npos) << r.out;
}

TEST(Cli, BadScenarioNamesFileLineAndKey) {
  const fs::path d = tmp("bad_scenario");
  fs::create_directories(d);
  std::ofstream(d / "s.yaml") << "scene: " << DYNOBS_SOURCE_DIR << "/scenes/table2_world.xml\n"
                              << "drone:\n  path: [[0, 0], [1, 0]]\n  sped: 2\n";
  const auto r = sh("sim " + (d / "s.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("s.yaml:4:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("drone.sped"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Cli, AnActorRouteThroughAPillarIsRefusedNamingTheFileTheActorAndTheGeom) {
  const fs::path d = tmp("clash_scenario");
  fs::create_directories(d);
  // cuboid_world.xml's pillar1 stands at (8.5, 2.5) with a 0.25 m radius: a 1 m wide cuboid
  // going along x = 9 runs into it.
  std::ofstream(d / "s.yaml") << "scene: " << DYNOBS_SOURCE_DIR << "/scenes/cuboid_world.xml\n"
                              << "duration: 8\ndrone:\n  path: [[-11, 0], [8, 0]]\n"
                              << "actors:\n  - id: 3\n    type: cuboid\n    size: [1.5, 1.0, 0.9]\n"
                              << "    motion: {type: waypoints, points: [[9, 8], [9, -6]]}\n";
  for (const char* cmd : {"sim", "run"}) {
    const auto r =
        sh(std::string(cmd) + " " + (d / "s.yaml").string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 1) << cmd;
    EXPECT_NE(r.out.find((d / "s.yaml").string() + ": "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("actors[0] (id 3, cuboid)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("'pillar1'"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(d / "out")) << cmd;
  }
}

TEST(Cli, SweepRunsJobsAndResumes) {
  const fs::path d = tmp("sweep");
  const std::string cmd =
      "sweep table2_cuboid --duration 1 --seeds 1..2 --set perception.dbscan.eps=0.3,0.4 --quiet "
      "--jobs 2 --out " +
      d.string();
  auto r = sh(cmd);
  ASSERT_EQ(r.code, 0) << r.out;
  int jobs = 0;
  for (const auto& e : fs::directory_iterator(d / "jobs")) jobs += e.path().extension() == ".json";
  EXPECT_EQ(jobs, 4);
  const std::string csv = read_text(d / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  // Interrupted: one result missing (and a stale temporary) -> only that job runs again.
  fs::remove(d / "jobs" / "seed-2__method-paper__perception.dbscan.eps-0.4.json");
  r = sh(cmd);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 jobs, 3 already complete"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(d / "sweep.csv"), csv);  // deterministic jobs: the same merged result
}

TEST(Cli, SweepArrayTasksByHandMergeToTheLocalBytes) {
  // --backend print: the manifest and the array script; the tasks run in any order, as Slurm
  // would run them; --resume merges. The merged file is the local backend's, byte for byte.
  const std::string spec =
      "sweep table2_cuboid --duration 1 --seeds 1..2 --set perception.dbscan.eps=0.3,0.4 --quiet ";
  const fs::path local = tmp("sweep_local"), d = tmp("sweep_print");
  ASSERT_EQ(sh(spec + "--jobs 2 --plot --out " + local.string()).code, 0);
  EXPECT_EQ(read_text(local / "sweep.png").substr(0, 4), "\x89PNG");  // MOTA against eps
  auto r = sh(spec + "--backend print --jobs-per-task 3 --slurm-args \"--time=5 --mem=1G\" --out " +
              d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(
      r.out.find("sbatch --parsable --array=0-1 --time=5 --mem=1G " + d.string() + "/sweep.sbatch"),
      std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(d / "manifest.json"));
  EXPECT_NE(read_text(d / "sweep.sbatch").find(" sweep-task '" + d.string() + "' "),
            std::string::npos);
  EXPECT_FALSE(fs::exists(d / "sweep.csv"));
  r = sh("sweep-task " + d.string() + " 2");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("has tasks 0..1"), std::string::npos) << r.out;
  r = sh("sweep-task " + d.string() + " 1");  // the last chunk first
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("1 jobs run, 0 already complete"), std::string::npos) << r.out;
  r = sh("sweep --resume " + d.string());  // not complete: prints the command for task 0 only
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--array=0 "), std::string::npos) << r.out;
  ASSERT_EQ(sh("sweep-task " + d.string() + " 0").code, 0);
  r = sh("sweep --resume " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 jobs, 4 already complete"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(d / "sweep.csv"), read_text(local / "sweep.csv"));
  EXPECT_EQ(read_text(d / "summary.csv"), read_text(local / "summary.csv"));
  // A resume takes nothing but the directory and the way of running it.
  r = sh("sweep --resume " + d.string() + " --seeds 1..3");
  EXPECT_EQ(r.code, 2) << r.out;
}

TEST(Cli, RenderWritesAVideoAndRejectsBadOptions) {
  const fs::path d = tmp("render");
  fs::create_directories(d);
  const std::string common = "render table2_cuboid --duration 0.5 --quiet --size 320x240 --fps 20 ";
  auto r = sh(common + "--out " + (d / "v.mp4").string() + " --still " + (d / "s.png").string() +
              " --still-at 0.3");
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(d / "s.png"));
  FILE* p = popen(("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                   "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
                   (d / "v.mp4").string())
                      .c_str(),
                  "r");
  ASSERT_NE(p, nullptr);
  char line[256] = "";
  ASSERT_NE(fgets(line, sizeof line, p), nullptr);
  pclose(p);
  EXPECT_EQ(std::string(line), "h264,320,240,10\n");  // 0.5 s at 20 fps
  r = sh(common + "--camera sideways --out " + (d / "x.mp4").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("sideways"), std::string::npos) << r.out;
  r = sh(common + "--size 320by240 --out " + (d / "x.mp4").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("320by240"), std::string::npos) << r.out;
  r = sh(common + "--out /nonexistent/dir/x.mp4");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("/nonexistent/dir/x.mp4"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "x.mp4"));
}

TEST(Cli, OnlyCommandsThatDrawLoadTheRenderingStack) {
  // The shared objects a process opens, as the dynamic loader reports them.
  const auto opened = [](const std::string& args, const std::string& binary = DYNOBS_BIN) {
    return sh(args, binary, "LD_DEBUG=files ");
  };
  for (const std::string args : {"--help", "scenarios", "perceive --help"}) {
    SCOPED_TRACE(args);
    const auto r = opened(args);
    ASSERT_EQ(r.code, 0) << r.out;
    ASSERT_NE(r.out.find("libmujoco"), std::string::npos) << r.out;  // the loader did report
    for (const char* lib : {"libOSMesa", "libLLVM", "libavcodec", "libglfw", "libdynobs_draw"})
      EXPECT_EQ(r.out.find(lib), std::string::npos) << lib;
  }
  const fs::path d = tmp("draw_module");
  fs::create_directories(d);
  const std::string still =
      "render table2_cuboid --duration 0.2 --quiet --size 64x48 --still-at "
      "0.1 --still ";
  auto r = opened(still + (d / "a.png").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("libOSMesa"), std::string::npos);
  EXPECT_NE(r.out.find("libdynobs_draw.so"), std::string::npos);
  // Installed, PREFIX/bin/dynobs finds PREFIX/LIBDIR/dynobs/libdynobs_draw.so; without it, the
  // error names where it looked.
  const fs::path prefix = tmp("draw_prefix"), lib = prefix / DYNOBS_INSTALL_LIBDIR / "dynobs";
  fs::create_directories(prefix / "bin");
  fs::copy_file(DYNOBS_BIN, prefix / "bin/dynobs");
  fs::copy(fs::path(DYNOBS_BIN).parent_path() / "share", prefix / "share",
           fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  r = sh(still + (d / "b.png").string(), (prefix / "bin/dynobs").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find((lib / "libdynobs_draw.so").string() + ": not found"), std::string::npos)
      << r.out;
  fs::create_directories(lib);
  fs::copy_file(DYNOBS_DRAW_MODULE_FILE, lib / "libdynobs_draw.so");
  r = sh(still + (d / "b.png").string(), (prefix / "bin/dynobs").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(read_text(d / "a.png"), read_text(d / "b.png"));
}

TEST(Cli, ViewShowsFramesUnderXvfb) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run not installed";
  const std::string cmd =
      "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(DYNOBS_BIN) +
      " view table2_cuboid --duration 1 --size 320x240 --speed 16 --max-frames 4 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_NE(out.find("view: showed 4 frames"), std::string::npos) << out;
}

TEST(Cli, RunRendersWhileItRuns) {
  const fs::path d = tmp("run_video");
  fs::create_directories(d);
  const auto r = sh("run table2_cuboid --duration 0.5 --quiet --size 320x240 --video " +
                    (d / "v.mp4").string() + " --json " + (d / "m.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("MOTA"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(d / "v.mp4"), 1000u);
  EXPECT_NE(read_text(d / "m.json").find("\"mota\""), std::string::npos);
}

TEST(Cli, Table2WritesItsTablesAndTheMotaPicture) {
  const fs::path out = tmp("table2");
  const auto r =
      sh("table2 --seeds 1 --duration 1.5 --methods paper,dynobs --scenarios "
         "table2_cuboid,static_only --quiet --out " +
         out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"table2.md", "table2.json", "table2.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The picture is a whole PNG under its final name, with no temporary file left beside it.
  const std::string png = read_text(out / "table2_mota.png");
  ASSERT_GT(png.size(), 1000u) << r.out;
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(out / "table2_mota.png.tmp.png"));
  EXPECT_NE(r.out.find("table2_mota.png"), std::string::npos) << r.out;
}
