// The fuzzers' seed corpora (tests/fuzz/corpus/TARGET) are valid files of their formats: each is
// read without an error, so fuzzing starts from inputs that reach the readers' whole depth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "dynobs/io/gt.hpp"
#include "dynobs/io/params_file.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/io/tum.hpp"
#include "temp_dir.hpp"

namespace {

std::vector<std::string> seeds(const std::string& target) {
  std::vector<std::string> out;
  for (const auto& e :
       std::filesystem::directory_iterator(DYNOBS_SOURCE_DIR "/tests/fuzz/corpus/" + target))
    out.push_back(e.path().string());
  return out;
}

TEST(IoFuzzCorpus, PcdSeedsAreReadWithTheirPoints) {
  ASSERT_GE(seeds("pcd").size(), 3u);
  for (const std::string& f : seeds("pcd")) {
    SCOPED_TRACE(f);
    EXPECT_NO_THROW(dynobs::io::read_pcd(f));
  }
  // The three encodings of one cloud: 4 points, one of them NaN (dropped).
  const std::string dir = DYNOBS_SOURCE_DIR "/tests/fuzz/corpus/pcd/";
  for (const char* name : {"ascii.pcd", "binary.pcd", "binary_compressed.pcd"}) {
    SCOPED_TRACE(name);
    const dynobs::Scan s = dynobs::io::read_pcd(dir + name);
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_FLOAT_EQ(s.points[1].x(), -3.25f);
    EXPECT_EQ(s.line[1], 3);
    ASSERT_EQ(s.label.size(), 3u);
    EXPECT_EQ(s.label[1], -1);
  }
}

TEST(IoFuzzCorpus, TextSeedsAreRead) {
  for (const std::string& f : seeds("tum")) EXPECT_FALSE(dynobs::io::read_tum(f).empty()) << f;
  for (const std::string& f : seeds("gt_csv")) EXPECT_FALSE(dynobs::io::read_gt(f).empty()) << f;
  for (const std::string& f : seeds("tracks_csv"))
    EXPECT_FALSE(dynobs::io::read_tracks(f).empty()) << f;
  for (const std::string& f : seeds("frames_csv"))
    EXPECT_FALSE(dynobs::io::read_frame_index(f).empty()) << f;
  for (const std::string& f : seeds("params")) {
    dynobs::PipelineConfig config;
    EXPECT_NO_THROW(dynobs::io::apply_params_file(config, f)) << f;
  }
}

/// What read_pcd says about the fuzzer's crash input tests/fuzz/crashes/NAME ("" if it accepts it).
std::string crash_error(const std::string& name) {
  return dynobs::test::error_of(
      [&] { dynobs::io::read_pcd(DYNOBS_SOURCE_DIR "/tests/fuzz/crashes/" + name); });
}

}  // namespace

// The inputs with which fuzz_pcd crashed PCL's PCDReader or broke read_pcd's promise of finite
// points, in the order found (2026-12-15), each with what read_pcd now says, before PCL reads it.
namespace {

struct Crash {
  const char* file;      // in tests/fuzz/crashes/
  const char* expected;  // part of the error
};
const Crash kPcdCrashes[] = {
    // a header line of one blank: PCL dereferenced a null pointer (655,929 executions)
    {"pcd-blank-header-line.pcd", "line 3: starts with a blank"},
    // header lines of stray carriage returns, the same crash (37,430)
    {"pcd-carriage-return-lines.pcd", "is a lone carriage return"},
    // a FIELDS line with bytes PCL splits at in one place and not another: freed memory (1,044,650)
    {"pcd-control-byte-field-name.pcd", "line 2: holds byte 0x"},
    // an F8 coordinate beyond the float range became an infinite point (706,909)
    {"pcd-double-beyond-float.pcd", "32-bit float range"},
    // PCL's parser reads on past DATA: a FIELDS line inside binary data replaced the fields
    // (35,466)
    {"pcd-header-inside-data.pcd", "after the DATA line, starts with FIELDS"},
    // PCL stops its header at a line of one carriage return, then uses fields it never read
    // (700,078)
    {"pcd-lone-carriage-return.pcd", "line 1: is a lone carriage return"},
    // a second, empty FIELDS line: PCL replaced the fields by none and read past its buffer
    // (2,166,336 executions after the fix above)
    {"pcd-second-empty-fields.pcd", "repeats FIELDS (first on line 14"},
};

}  // namespace

TEST(IoFuzzCrashes, EveryPcdCrashInputIsRefusedNamingTheFileAndTheCause) {
  std::set<std::string> listed;
  for (const Crash& c : kPcdCrashes) {
    listed.insert(c.file);
    const std::string msg = crash_error(c.file);
    EXPECT_NE(msg.find(c.file), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.file << ": " << msg;
  }
  // A crash input checked in without an entry above is a regression nobody tests.
  for (const auto& e :
       std::filesystem::directory_iterator(DYNOBS_SOURCE_DIR "/tests/fuzz/crashes")) {
    if (e.path().extension() != ".pcd") continue;
    EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path() << " is not listed";
  }
}

// A comment may hold UTF-8 text (a place name): the control-byte rule does not refuse real files.
TEST(IoFuzzCrashes, PcdCommentsMayHoldUtf8) {
  dynobs::test::TempDir d;
  const std::string file = d.file("utf8.pcd");
  dynobs::test::write_text(file,
                           "# recorded in Z\xc3\xbcrich\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
                           "TYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                           "POINTS 1\nDATA ascii\n1 2 3\n");
  const auto cloud = dynobs::io::read_pcd(file);
  ASSERT_EQ(cloud.points.size(), 1u);
  EXPECT_FLOAT_EQ(cloud.points[0].y(), 2.0f);
}
