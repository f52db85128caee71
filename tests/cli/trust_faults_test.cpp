// Faults between the sensor and the perception (issue 13, item 8): dynobs faults never crashes,
// whatever the fault (every frame dropped, a blinded sensor), writes the same bytes for the same
// seeds, and its no-fault runs are `dynobs run` to the last digit of MOTA.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::test::dynobs_cli;
using dynobs::test::read_text;

namespace {

fs::path tmp(const std::string& name) {
  return dynobs::test::scratch("faults", name);
}

// A tiny study: 3 s, seed 1, dropped frames and blinded seconds at 0, 50 % and 100 %.
const std::string kStudy =
    "faults --scenarios table2_pedestrians --seeds 1 --duration 3 --faults drop,blinded "
    "--rates 0,0.5,1 --jobs 2 --quiet --out ";

const fs::path& study() {
  static const fs::path dir = [] {
    const fs::path d = tmp("study");
    const auto r = dynobs_cli(kStudy + d.string());
    EXPECT_EQ(r.code, 0) << r.out;
    return d;
  }();
  return dir;
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_text(p));
}

// The run of `method` under `fault` at `rate` in faults.json.
nlohmann::json run_of(const nlohmann::json& j, const std::string& method, const std::string& fault,
                      double rate) {
  for (const auto& r : j.at("runs"))
    if (r.at("method") == method && r.at("fault") == fault && r.at("rate").get<double>() == rate)
      return r;
  ADD_FAILURE() << "no run " << method << " " << fault << " " << rate;
  return {};
}

}  // namespace

TEST(TrustFaults, AStudyWritesItsTablesAndPictureAndTheSameBytesAgain) {
  const fs::path& d = study();
  for (const char* f : {"faults.csv", "faults.json", "faults.png"})
    EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
  EXPECT_GT(fs::file_size(d / "faults.png"), 10000u);
  // 2 methods x 2 faults x 3 rates, one CSV row each.
  const std::string csv = read_text(d / "faults.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12) << csv;
  const fs::path again = tmp("again");
  const auto r = dynobs_cli(kStudy + again.string() + " --no-plot");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(read_text(again / "faults.csv"), csv);
  EXPECT_EQ(read_text(again / "faults.json"), read_text(d / "faults.json"));
  EXPECT_FALSE(fs::exists(again / "faults.png"));
  // The directory is the study's own: a second study into it needs --force.
  EXPECT_NE(dynobs_cli(kStudy + again.string()).code, 0);
}

TEST(TrustFaults, NoFaultIsThePlainRunToTheLastDigit) {
  const auto j = read_json(study() / "faults.json");
  for (const char* method : {"paper", "dynobs"}) {
    SCOPED_TRACE(method);
    const fs::path plain = tmp(std::string("run_") + method + ".json");
    const auto r = dynobs_cli(std::string("run table2_pedestrians --seed 1 --duration 3 --quiet ") +
                              "--method " + method + " --json " + plain.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const auto run = read_json(plain);
    const double mota = run.at("metrics").at("mota").get<double>();
    ASSERT_GT(run.at("metrics").at("num_gt").get<long>(), 0);
    for (const char* fault : {"drop", "blinded"}) {
      const auto f = run_of(j, method, fault, 0.0);
      EXPECT_EQ(f.at("mota").get<double>(), mota) << fault;
      EXPECT_EQ(f.at("frames_delivered"), run.at("frames"));
      EXPECT_EQ(f.at("num_gt"), run.at("metrics").at("num_gt"));
    }
  }
}

TEST(TrustFaults, EveryFrameDroppedOrBlindedIsScoredWithoutACrash) {
  const auto j = read_json(study() / "faults.json");
  for (const char* method : {"paper", "dynobs"}) {
    SCOPED_TRACE(method);
    // Every frame dropped: nothing delivered, nothing scored (MOTA undefined: null).
    const auto all_dropped = run_of(j, method, "drop", 1.0);
    EXPECT_EQ(all_dropped.at("frames_delivered"), 0);
    EXPECT_TRUE(all_dropped.at("mota").is_null());
    // Half the frames dropped: fewer delivered, still scored.
    const auto half = run_of(j, method, "drop", 0.5);
    EXPECT_GT(half.at("frames_delivered").get<int>(), 0);
    EXPECT_LT(half.at("frames_delivered").get<int>(), 30);
    // Two blinded seconds of three (round(0.5 x 3)): every frame arrives, two thirds of them
    // empty.
    const auto blind = run_of(j, method, "blinded", 0.5);
    EXPECT_EQ(blind.at("frames_delivered"), 30);
    const auto clear = run_of(j, method, "blinded", 0.0);
    EXPECT_LT(blind.at("points_delivered").get<long>(), clear.at("points_delivered").get<long>());
    EXPECT_GT(blind.at("points_delivered").get<long>(), 0);
    // Blind throughout: no point at all, no detection, MOTA 0 (every object missed).
    const auto blind_all = run_of(j, method, "blinded", 1.0);
    EXPECT_EQ(blind_all.at("points_delivered"), 0);
    EXPECT_EQ(blind_all.at("mota").get<double>(), 0.0);
  }
}

TEST(TrustFaults, BadFaultsAndRatesAreRefused) {
  const fs::path d = tmp("bad");
  auto run = [&](const std::string& args) {
    return dynobs_cli("faults --duration 1 --seeds 1 --quiet --out " + d.string() + " " + args);
  };
  auto r = run("--faults drop,frobnicate");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown fault 'frobnicate'"), std::string::npos) << r.out;
  r = run("--faults drop --rates 0,1.5");
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("fault drop: rate 1.5"), std::string::npos) << r.out;
  r = run("--rates 0,x");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(fs::exists(d));
}
