// The fuzzers' seed corpora (tests/fuzz/corpus/TARGET) are valid files of their formats: each is
// read without an error, so fuzzing starts from inputs that reach the readers' whole depth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

// Found by fuzz_pcd (1,000,000-execution run, 2026-12-15): a header line of one blank made PCL's
// PCDReader dereference a null pointer. read_pcd now refuses it, naming the line.
TEST(IoFuzzCrashes, APcdHeaderLineOfBlanksIsRefusedBeforePclReadsIt) {
  const std::string msg = crash_error("pcd-blank-header-line.pcd");
  EXPECT_NE(msg.find("pcd-blank-header-line.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("starts with a blank"), std::string::npos) << msg;
}

// Found by fuzz_pcd after the fix above (37,430 executions): header lines of stray carriage
// returns crashed PCL the same way.
TEST(IoFuzzCrashes, PcdHeaderLinesOfCarriageReturnsAreRefusedBeforePclReadsThem) {
  const std::string msg = crash_error("pcd-carriage-return-lines.pcd");
  EXPECT_NE(msg.find("pcd-carriage-return-lines.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is a lone carriage return"), std::string::npos) << msg;
}

// Found by fuzz_pcd after the fixes above (1,044,650 executions): a FIELDS line holding bytes PCL
// splits at in one place and not in another (a vertical tab among 0xff bytes) made PCL's reader
// use freed memory.
TEST(IoFuzzCrashes, PcdHeaderLinesWithControlBytesAreRefusedBeforePclReadsThem) {
  const std::string msg = crash_error("pcd-control-byte-field-name.pcd");
  EXPECT_NE(msg.find("pcd-control-byte-field-name.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("holds byte 0x"), std::string::npos) << msg;
}

// A comment may hold UTF-8 text (a place name), so the rule above does not refuse real files.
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

// Found by fuzz_pcd after the fixes above (706,909 executions): an F8 coordinate beyond the float
// range became an infinite point. It is refused, naming the point and field, never narrowed.
TEST(IoFuzzCrashes, APcdCoordinateBeyondTheFloatRangeIsRefused) {
  const std::string msg = crash_error("pcd-double-beyond-float.pcd");
  EXPECT_NE(msg.find("pcd-double-beyond-float.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("32-bit float range"), std::string::npos) << msg;
}

// Found by fuzz_pcd after the fixes above (35,466 executions): PCL's header parser reads on past
// the DATA line while lines look like header lines, so a FIELDS line inside binary data replaced
// the fields. Such data is refused, naming its line.
TEST(IoFuzzCrashes, HeaderLinesInsideTheDataAreRefusedBeforePclReadsThem) {
  const std::string msg = crash_error("pcd-header-inside-data.pcd");
  EXPECT_NE(msg.find("pcd-header-inside-data.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("after the DATA line, starts with FIELDS"), std::string::npos) << msg;
}

// Found by fuzz_pcd after the fixes above (700,078 executions): PCL skips an empty header line but
// stops at a line of one carriage return, and then dereferences fields it never read.
TEST(IoFuzzCrashes, ALoneCarriageReturnLineIsRefusedBeforePclReadsIt) {
  const std::string msg = crash_error("pcd-lone-carriage-return.pcd");
  EXPECT_NE(msg.find("pcd-lone-carriage-return.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 1: is a lone carriage return"), std::string::npos) << msg;
}
