#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/text.hpp"
#include "temp_dir.hpp"

using dynobs::io::CsvTable;
using dynobs::test::error_of;

TEST(IoCsv, ColumnsByNameCrlfNoTrailingNewline) {
  const CsvTable t = CsvTable::parse("b,extra,a\r\n1.5,zz,7\r\n\r\n-2,yy,8", "t.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.get_int(0, t.column("a")), 7);
  EXPECT_DOUBLE_EQ(t.get_double(0, t.column("b")), 1.5);
  EXPECT_EQ(t.get_int(1, t.column("a")), 8);
  EXPECT_EQ(t.text(1, t.column("extra")), "yy");
  EXPECT_EQ(t.line(1), 4);  // the blank line 3 is skipped but counted
}

TEST(IoCsv, ErrorsNameFileLineAndColumn) {
  const CsvTable t = CsvTable::parse("x,vx\n1,2\n3,abc\n", "gt.csv");
  EXPECT_EQ(error_of([&] { t.get_double(1, t.column("vx")); }),
            "gt.csv:3: column 'vx': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { t.column("vy"); }), "gt.csv: missing column 'vy'");
  EXPECT_EQ(error_of([&] { t.get_int(0, t.column("x")); }), "");
  EXPECT_EQ(error_of([&] { CsvTable::parse("a,b,c\n1,2,3\n1,2\n", "f.csv"); }),
            "f.csv:3: expected 3 fields, got 2");
  EXPECT_EQ(error_of([&] { CsvTable::parse("a,b,a\n", "f.csv"); }),
            "f.csv:1: duplicate column 'a' in header");
}

TEST(IoCsv, EmptyFileIsAnErrorNamingIt) {
  dynobs::test::TempDir d;
  dynobs::test::write_text(d.file("empty.csv"), "");
  const std::string msg = error_of([&] { CsvTable::read(d.file("empty.csv")); });
  EXPECT_NE(msg.find("empty.csv: empty file"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { CsvTable::read(d.file("missing.csv")); }).find("missing.csv"),
            std::string::npos);
}

TEST(IoCsv, TypedGettersRejectJunk) {
  const CsvTable t = CsvTable::parse("n,b,f\n12x,2,nan\n", "f.csv");
  EXPECT_EQ(error_of([&] { t.get_int(0, 0); }),
            "f.csv:2: column 'n': expected an integer, got '12x'");
  EXPECT_EQ(error_of([&] { t.get_bool(0, 1); }), "f.csv:2: column 'b': expected 0 or 1, got '2'");
  EXPECT_EQ(error_of([&] { t.get_double(0, 2); }),
            "f.csv:2: column 'f': expected a finite number, got 'nan'");
  EXPECT_TRUE(std::isnan(t.get_double(0, 2, true)));
}

TEST(IoCsv, FormatFixedIsDeterministic) {
  EXPECT_EQ(dynobs::io::format_fixed(1.0 / 3.0, 6), "0.333333");
  EXPECT_EQ(dynobs::io::format_fixed(-0.0000001, 6), "0.000000");  // no "-0.000000"
  EXPECT_EQ(dynobs::io::format_fixed(-2.5, 1), "-2.5");
  EXPECT_EQ(dynobs::io::format_fixed(1e300, 2).size(), 304u);  // no truncation
  EXPECT_THROW(dynobs::io::check_csv_text("a,b", "class"), std::invalid_argument);
}

TEST(IoCsv, FormatExactReadsBackTheSameDouble) {
  using dynobs::io::format_exact;
  EXPECT_EQ(format_exact(0.1), "0.1");
  EXPECT_EQ(format_exact(3 * 0.1), "0.30000000000000004");
  EXPECT_EQ(format_exact(12.0), "12");
  EXPECT_EQ(format_exact(-0.0), "0");
  EXPECT_EQ(format_exact(-2.5), "-2.5");
  EXPECT_EQ(format_exact(std::nan("")), "nan");
  for (const double v : {1e300, -1e-300, 5e-324, 1.7976931348623157e308, 1200.0000000000002})
    EXPECT_EQ(*dynobs::text::to_double(format_exact(v)), v) << format_exact(v);
  for (int k = 0; k < 10000; ++k) {
    const double v = k * 0.005;  // the simulator's clock: steps times the step
    ASSERT_EQ(*dynobs::text::to_double(format_exact(v)), v) << k;
  }
}
