// OutputPlan: inputs are never outputs, outputs never collide, directories are never mixed.
#include "dynobs/app/outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "temp_dir.hpp"

namespace fs = std::filesystem;
using dynobs::app::OutputError;
using dynobs::app::OutputPlan;
using dynobs::test::error_of;
using dynobs::test::TempDir;
using dynobs::test::write_text;

namespace {

/// A recording-like input directory with two files.
std::string make_input(const TempDir& d) {
  fs::create_directories(d.file("rec/frames"));
  write_text(d.file("rec/poses.txt"), "0 0 0 0 0 0 0 1\n");
  write_text(d.file("rec/frames/000000.pcd"), "pcd");
  return d.file("rec");
}

}  // namespace

TEST(AppOutputs, AnOutputThatIsOrLiesInsideAnInputIsRefused) {
  TempDir d;
  const std::string rec = make_input(d);
  for (const std::string& out : {rec + "/poses.txt", rec + "/frames/000000.pcd", rec + "/new.csv",
                                 rec, rec + "/../rec/poses.txt", rec + "/"}) {
    SCOPED_TRACE(out);
    const std::string e =
        error_of([&] { OutputPlan().input("DIR", rec).file("--out", out).check(); });
    EXPECT_NE(e.find("--out " + out + ": refused"), std::string::npos) << e;
    EXPECT_NE(e.find("input DIR " + rec), std::string::npos) << e;
  }
  const std::string e = error_of(
      [&] { OutputPlan().input("DIR", rec).directory("--labels", rec + "/frames").check(); });
  EXPECT_NE(e.find("--labels"), std::string::npos) << e;
  EXPECT_EQ(dynobs::test::read_text(rec + "/poses.txt"), "0 0 0 0 0 0 0 1\n");
}

TEST(AppOutputs, ALinkToAnInputIsTheInput) {
  TempDir d;
  const std::string rec = make_input(d);
  fs::create_symlink(rec + "/poses.txt", d.file("link.txt"));
  fs::create_directory_symlink(rec, d.file("reclink"));
  EXPECT_THROW(OutputPlan().input("DIR", rec).file("--out", d.file("link.txt")).check(),
               OutputError);
  EXPECT_THROW(OutputPlan().input("DIR", rec).file("--out", d.file("reclink/x.csv")).check(),
               OutputError);
  EXPECT_THROW(
      OutputPlan().input("--gt", rec + "/poses.txt").file("--json", d.file("link.txt")).check(),
      OutputError);
}

TEST(AppOutputs, AnInputInsideAnOutputDirectoryIsRefused) {
  TempDir d;
  const std::string rec = make_input(d);
  const std::string e = error_of(
      [&] { OutputPlan().input("SCENARIO", rec + "/poses.txt").directory("--out", rec).check(); });
  EXPECT_NE(e.find("lies inside this output directory"), std::string::npos) << e;
  // A destination (tables: files replaced one by one) may hold an input that it does not write.
  EXPECT_NO_THROW(OutputPlan()
                      .input("SCENARIO", rec + "/poses.txt")
                      .destination("--out", rec)
                      .file("--out", rec + "/table2.md")
                      .check());
}

TEST(AppOutputs, TwoOutputsThatAreTheSamePathOrNestedAreRefused) {
  TempDir d;
  std::string e = error_of([&] {
    OutputPlan().file("--json", d.file("a.json")).file("--series", d.file("./a.json")).check();
  });
  EXPECT_NE(e.find("--series " + d.file("./a.json") + ": refused: it is also the output --json"),
            std::string::npos)
      << e;
  e = error_of([&] {
    OutputPlan().directory("--out", d.file("run")).file("--video", d.file("run/v.mp4")).check();
  });
  EXPECT_NE(e.find("output directory --out"), std::string::npos) << e;
  e = error_of([&] {
    OutputPlan()
        .directory("--labels", d.file("x"))
        .directory("--dump-stages", d.file("x/s"))
        .check();
  });
  EXPECT_NE(e.find("--dump-stages"), std::string::npos) << e;
  EXPECT_NO_THROW(OutputPlan()
                      .file("--json", d.file("a.json"))
                      .file("--series", d.file("b.csv"))
                      .directory("--out", d.file("run"))
                      .check());
}

TEST(AppOutputs, AnOutputFileNeedsAnExistingDirectory) {
  TempDir d;
  const std::string e =
      error_of([&] { OutputPlan().file("--json", d.file("no/such/m.json")).check(); });
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  EXPECT_THROW(OutputPlan().file("--json", d.str()).check(), OutputError);  // a directory
  write_text(d.file("f"), "x");
  EXPECT_THROW(OutputPlan().directory("--out", d.file("f")).check(), OutputError);
}

TEST(AppOutputs, ANonEmptyDirectoryIsRefusedUnlessForcedAndNothingIsRemovedBeforeTheResult) {
  TempDir d;
  fs::create_directories(d.file("out/frames"));
  write_text(d.file("out/frames/000099.pcd"), "stale");
  write_text(d.file("out/poses.txt"), "stale");
  const OutputPlan plan = OutputPlan().directory("--out", d.file("out"));
  const std::string e = error_of([&] { plan.prepare(false); });
  EXPECT_NE(e.find("not empty"), std::string::npos) << e;
  EXPECT_NE(e.find("--force"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(d.file("out/poses.txt")));  // refused: nothing touched
  plan.prepare(true);
  EXPECT_TRUE(fs::exists(d.file("out/poses.txt")));  // allowed, but kept until replaced
  // New and empty directories need no --force; a destination is created.
  EXPECT_NO_THROW(OutputPlan().directory("--out", d.file("new")).prepare(false));
  OutputPlan().destination("--out", d.file("a/b")).prepare(false);
  EXPECT_TRUE(fs::is_directory(d.file("a/b")));
}

TEST(AppOutputs, AStagedDirectoryReplacesTheOldOneWholeOnlyWhenCommitted) {
  TempDir d;
  fs::create_directories(d.file("out/frames"));
  write_text(d.file("out/frames/000099.pcd"), "stale");
  {
    // Abandoned (an error mid-run): the old result stays, the temporary directory goes.
    dynobs::app::StagedDirectory stage(d.file("out"));
    ASSERT_NE(stage.path(), d.file("out"));
    write_text(stage.path() + "/poses.txt", "new");
    EXPECT_FALSE(fs::exists(d.file("out/poses.txt")));
  }
  EXPECT_TRUE(fs::exists(d.file("out/frames/000099.pcd")));
  EXPECT_EQ(d.entries(), std::vector<std::string>{"out"});
  {
    dynobs::app::StagedDirectory stage(d.file("out"));
    write_text(stage.path() + "/poses.txt", "new");
    stage.commit();
  }
  EXPECT_FALSE(fs::exists(d.file("out/frames")));  // replaced whole, never mixed
  EXPECT_EQ(dynobs::test::read_text(d.file("out/poses.txt")), "new");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"out"});
  // A new directory, in a parent that does not exist yet.
  dynobs::app::StagedDirectory fresh(d.file("x/y"));
  fresh.commit();
  EXPECT_TRUE(fs::is_directory(d.file("x/y")));
  EXPECT_TRUE(dynobs::app::StagedDirectory("").path().empty());
}

TEST(AppOutputs, ForceNeverEmptiesTheWorkingDirectoryOrItsParents) {
  TempDir d;
  fs::create_directories(d.file("work/sub"));
  write_text(d.file("work/keep.txt"), "keep");
  const fs::path old = fs::current_path();
  fs::current_path(d.file("work/sub"));
  write_text(d.file("work/sub/x"), "x");
  EXPECT_THROW(OutputPlan().directory("--out", ".").prepare(true), OutputError);
  EXPECT_THROW(OutputPlan().directory("--out", "..").prepare(true), OutputError);
  fs::current_path(old);
  EXPECT_TRUE(fs::exists(d.file("work/keep.txt")));
  EXPECT_TRUE(fs::exists(d.file("work/sub/x")));
  EXPECT_THROW(OutputPlan().directory("--out", "/").prepare(true), OutputError);
}
