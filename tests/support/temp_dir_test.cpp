// temp_dir.hpp: a fresh, private directory per test and tag, gone afterwards.
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using dynobs::test::TempDir;

namespace {

TEST(TempDir, IsFreshNamedAfterTheTestAndRemovedWithItsContents) {
  fs::path kept;
  {
    TempDir d;
    kept = d.path();
    EXPECT_TRUE(fs::is_directory(kept));
    EXPECT_TRUE(d.entries().empty());
    EXPECT_NE(d.str().find("TempDir_IsFreshNamedAfterTheTestAndRemovedWithItsContents"),
              std::string::npos)
        << d.str();
    fs::create_directories(d.file("sub/deeper"));
    dynobs::test::write_text(d.file("sub/deeper/x.txt"), "x");
    dynobs::test::write_text(d.file("a.txt"), "a");
    EXPECT_EQ(d.entries(), (std::vector<std::string>{"a.txt", "sub"}));
  }
  EXPECT_FALSE(fs::exists(kept));
}

TEST(TempDir, StaleContentsOfAnEarlierRunAreGone) {
  fs::path p;
  {
    TempDir d;
    p = d.path();
  }
  fs::create_directories(p);
  dynobs::test::write_text((p / "stale.txt").string(), "old");
  TempDir again;
  EXPECT_EQ(again.path(), p);
  EXPECT_TRUE(again.entries().empty());
}

TEST(TempDir, TagsGiveOneTestSeveralDirectories) {
  TempDir a("a"), b("b");
  EXPECT_NE(a.path(), b.path());
  dynobs::test::write_text(a.file("f"), "1");
  EXPECT_TRUE(b.entries().empty());
  EXPECT_EQ(dynobs::test::read_text(a.file("f")), "1");
  EXPECT_EQ(dynobs::test::error_of([] { throw std::runtime_error("why"); }), "why");
  EXPECT_EQ(dynobs::test::error_of([] {}), "");
}

}  // namespace
