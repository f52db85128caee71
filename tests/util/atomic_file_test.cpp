// util/atomic_file.hpp: a file is replaced whole or not at all, and no temporary is left behind.
#include "dynobs/util/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::test::TempDir;

TEST(UtilAtomicFile, WriteReplacesWholeFile) {
  TempDir d;
  dynobs::util::write_file_atomic(d.file("a.txt"), "first version, long");
  dynobs::util::write_file_atomic(d.file("a.txt"), "second");
  EXPECT_EQ(dynobs::util::read_file(d.file("a.txt")), "second");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"a.txt"});  // no temp file left
}

TEST(UtilAtomicFile, ThrowBeforeCommitLeavesNoFileAndKeepsOld) {
  TempDir d;
  // A new target: nothing at all remains.
  try {
    dynobs::util::AtomicOfstream out(d.file("new.txt"));
    out.stream() << "half of the data";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(d.entries().empty());
  // An existing target keeps its old content.
  dynobs::util::write_file_atomic(d.file("old.txt"), "old content");
  try {
    dynobs::util::AtomicOfstream out(d.file("old.txt"));
    out.stream() << "partial";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(dynobs::util::read_file(d.file("old.txt")), "old content");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"old.txt"});
}

TEST(UtilAtomicFile, UnwritableDirectoryNamesPath) {
  const std::string msg = dynobs::test::error_of(
      [] { dynobs::util::write_file_atomic("/nonexistent_dir_dynobs/x.txt", "x"); });
  EXPECT_NE(msg.find("/nonexistent_dir_dynobs/x.txt"), std::string::npos) << msg;
}

TEST(UtilAtomicFile, WritersOfTheirOwnWriteTheTemporaryThenCommit) {
  TempDir d;
  {
    dynobs::util::AtomicFile f(d.file("v.mp4"));
    EXPECT_EQ(f.temp_path().rfind(d.file("v.mp4.tmp."), 0), 0u) << f.temp_path();
    std::ofstream(f.temp_path()) << "frames";
    EXPECT_FALSE(std::filesystem::exists(d.file("v.mp4")));  // not before commit()
    f.commit();
  }
  EXPECT_EQ(dynobs::util::read_file(d.file("v.mp4")), "frames");
  {
    dynobs::util::AtomicFile f(d.file("w.mp4"));
    std::ofstream(f.temp_path()) << "half";
  }  // abandoned
  EXPECT_EQ(d.entries(), std::vector<std::string>{"v.mp4"});
}

TEST(UtilAtomicFile, TargetsThatCannotBeWrittenAreRefusedUpFront) {
  TempDir d;
  std::string e = dynobs::test::error_of([&] { dynobs::util::AtomicFile f(d.file("no/x.png")); });
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  e = dynobs::test::error_of([&] { dynobs::util::AtomicFile f(d.str()); });
  EXPECT_NE(e.find("is a directory"), std::string::npos) << e;
  EXPECT_TRUE(d.entries().empty());
}
