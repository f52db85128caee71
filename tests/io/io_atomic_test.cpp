#include <gtest/gtest.h>

#include <stdexcept>

#include "dynobs/io/atomic_file.hpp"
#include "dynobs/io/pcd.hpp"
#include "temp_dir.hpp"

using dynobs::test::TempDir;

TEST(IoAtomic, WriteReplacesWholeFile) {
  TempDir d;
  dynobs::io::write_file_atomic(d.file("a.txt"), "first version, long");
  dynobs::io::write_file_atomic(d.file("a.txt"), "second");
  EXPECT_EQ(dynobs::io::read_file(d.file("a.txt")), "second");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"a.txt"});  // no temp file left
}

TEST(IoAtomic, ThrowBeforeCommitLeavesNoFileAndKeepsOld) {
  TempDir d;
  // A new target: nothing at all remains.
  try {
    dynobs::io::AtomicOfstream out(d.file("new.txt"));
    out.stream() << "half of the data";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(d.entries().empty());
  // An existing target keeps its old content.
  dynobs::io::write_file_atomic(d.file("old.txt"), "old content");
  try {
    dynobs::io::AtomicOfstream out(d.file("old.txt"));
    out.stream() << "partial";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(dynobs::io::read_file(d.file("old.txt")), "old content");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"old.txt"});
}

TEST(IoAtomic, FailingWriterLeavesNoPartialPcd) {
  TempDir d;
  dynobs::Scan scan;
  scan.points.assign(3, Eigen::Vector3f(1, 2, 3));
  scan.time.assign(2, 0.f);  // wrong size: the writer must throw
  EXPECT_THROW(dynobs::io::write_pcd(d.file("f.pcd"), scan), std::invalid_argument);
  EXPECT_TRUE(d.entries().empty());
}

TEST(IoAtomic, UnwritableDirectoryNamesPath) {
  const std::string msg = dynobs::test::error_of(
      [] { dynobs::io::write_file_atomic("/nonexistent_dir_dynobs/x.txt", "x"); });
  EXPECT_NE(msg.find("/nonexistent_dir_dynobs/x.txt"), std::string::npos) << msg;
}
