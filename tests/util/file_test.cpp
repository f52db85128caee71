// util/file.hpp: a whole file, byte for byte, or an error naming it.
#include "dynobs/util/file.hpp"

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace {

TEST(UtilFile, ReadsEveryByte) {
  const dynobs::test::TempDir d;
  const std::string bytes("a\r\nb\0c\xff", 7);
  dynobs::test::write_text(d.file("x.bin"), bytes);
  EXPECT_EQ(dynobs::util::read_file(d.file("x.bin")), bytes);
  dynobs::test::write_text(d.file("empty"), "");
  EXPECT_EQ(dynobs::util::read_file(d.file("empty")), "");
}

TEST(UtilFile, AMissingFileIsAnErrorNamingIt) {
  const dynobs::test::TempDir d;
  const std::string e =
      dynobs::test::error_of([&] { dynobs::util::read_file(d.file("missing.txt")); });
  EXPECT_NE(e.find("missing.txt: cannot open file"), std::string::npos) << e;
}

}  // namespace
