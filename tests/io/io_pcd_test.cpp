#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "dynobs/io/pcd.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::Scan;
using dynobs::io::PcdEncoding;
using dynobs::test::error_of;
using dynobs::test::TempDir;
using dynobs::test::write_text;

namespace {

Scan random_scan(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-12.f, 12.f), t(0.f, 0.1f);
  std::uniform_int_distribution<int> line(0, 5), label(-1, 9);
  Scan s;
  for (std::size_t i = 0; i < n; ++i) {
    s.points.emplace_back(pos(rng), pos(rng), pos(rng));
    s.time.push_back(t(rng));
    s.line.push_back(static_cast<std::uint8_t>(line(rng)));
    s.label.push_back(label(rng));
  }
  s.label[0] = -2147483647 - 1;  // extremes of I4 survive
  s.label[1] = 2147483647;
  return s;
}

void expect_same(const Scan& a, const Scan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]) << i;  // bit-exact floats in both encodings
    EXPECT_EQ(a.time[i], b.time[i]) << i;
    EXPECT_EQ(a.line[i], b.line[i]) << i;
  }
  EXPECT_EQ(a.label, b.label);
}

}  // namespace

TEST(IoPcd, BinaryRoundTripEveryField) {
  TempDir d;
  const Scan s = random_scan(500, 1);
  dynobs::io::write_pcd(d.file("a.pcd"), s);
  expect_same(s, dynobs::io::read_pcd(d.file("a.pcd")));
}

TEST(IoPcd, AsciiRoundTripEveryField) {
  TempDir d;
  const Scan s = random_scan(200, 2);
  dynobs::io::write_pcd(d.file("a.pcd"), s, PcdEncoding::Ascii);
  expect_same(s, dynobs::io::read_pcd(d.file("a.pcd")));
}

TEST(IoPcd, HeaderMatchesPclLayoutAndDataIsPacked) {
  TempDir d;
  Scan s;
  s.points = {{1.f, 2.f, 3.f}, {-1.f, 0.5f, 7.f}};
  s.time = {0.f, 0.05f};
  s.line = {0, 5};
  s.label = {3, -1};
  dynobs::io::write_pcd(d.file("a.pcd"), s);
  const std::string bytes = dynobs::util::read_file(d.file("a.pcd"));
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x y z t line label\n"
      "SIZE 4 4 4 4 1 4\n"
      "TYPE F F F F U I\n"
      "COUNT 1 1 1 1 1 1\n"
      "WIDTH 2\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS 2\n"
      "DATA binary\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  ASSERT_EQ(bytes.size(), header.size() + 2 * 21);  // 21 bytes per point, no padding
  // Second point: z at offset 8, line at 16, label at 17.
  const char* p = bytes.data() + header.size() + 21;
  float z;
  std::int32_t label;
  std::memcpy(&z, p + 8, 4);
  std::memcpy(&label, p + 17, 4);
  EXPECT_EQ(z, 7.f);
  EXPECT_EQ(static_cast<unsigned char>(p[16]), 5);
  EXPECT_EQ(label, -1);
}

TEST(IoPcd, WriterIsDeterministic) {
  TempDir d;
  const Scan s = random_scan(300, 3);
  dynobs::io::write_pcd(d.file("a.pcd"), s);
  dynobs::io::write_pcd(d.file("b.pcd"), s);
  EXPECT_EQ(dynobs::util::read_file(d.file("a.pcd")), dynobs::util::read_file(d.file("b.pcd")));
}

TEST(IoPcd, ScanWriterEqualsGenericCloudWriter) {
  // write_pcd packs scans directly; it must give exactly the bytes of the generic writer.
  TempDir d;
  for (bool with_label : {true, false}) {
    Scan s = random_scan(100, 6);
    if (!with_label) s.label.clear();
    dynobs::io::PcdCloud c;
    c.points = s.points;
    c.fields.push_back({"t", 'F', 4, {s.time.begin(), s.time.end()}});
    c.fields.push_back({"line", 'U', 1, {s.line.begin(), s.line.end()}});
    if (with_label) c.fields.push_back({"label", 'I', 4, {s.label.begin(), s.label.end()}});
    dynobs::io::write_pcd(d.file("scan.pcd"), s);
    dynobs::io::write_pcd_cloud(d.file("cloud.pcd"), c);
    EXPECT_EQ(dynobs::util::read_file(d.file("scan.pcd")),
              dynobs::util::read_file(d.file("cloud.pcd")))
        << with_label;
  }
}

TEST(IoPcd, ReadsAnyFieldOrderTypeAndSizeAndOptionalFields) {
  TempDir d;
  // Foreign layout: extra fields, other types/sizes, x y z not first, COUNT 2 on one field.
  write_text(d.file("f.pcd"),
             "# written by hand\n"
             "VERSION .7\n"
             "FIELDS label intensity z y x line rgb\n"
             "SIZE 2 4 8 8 4 2 4\n"
             "TYPE I F F F F U U\n"
             "COUNT 1 2 1 1 1 1 1\n"
             "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
             "-1 0.5 0.25 3 2 1 4 0\n"
             "7 1 1 6.5 5.5 4.5 2 0\n");
  const Scan s = dynobs::io::read_pcd(d.file("f.pcd"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0], Eigen::Vector3f(1.f, 2.f, 3.f));
  EXPECT_EQ(s.points[1], Eigen::Vector3f(4.5f, 5.5f, 6.5f));
  EXPECT_EQ(s.line, (std::vector<std::uint8_t>{4, 2}));
  EXPECT_EQ(s.label, (std::vector<std::int32_t>{-1, 7}));
  EXPECT_EQ(s.time, (std::vector<float>{0.f, 0.f}));  // no t field: time 0
  // Only x y z: label empty, line 0; non-finite points are dropped.
  write_text(d.file("g.pcd"),
             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\nDATA ascii\n"
             "1 2 3\nnan nan nan\n4 5 6\n");
  const Scan g = dynobs::io::read_pcd(d.file("g.pcd"));
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[1], Eigen::Vector3f(4.f, 5.f, 6.f));
  EXPECT_TRUE(g.label.empty());
  EXPECT_EQ(g.line, (std::vector<std::uint8_t>{0, 0}));
}

TEST(IoPcd, EmptyLabelIsOmittedAndReadBackEmpty) {
  TempDir d;
  Scan s = random_scan(10, 4);
  s.label.clear();
  dynobs::io::write_pcd(d.file("a.pcd"), s);
  const std::string bytes = dynobs::util::read_file(d.file("a.pcd"));
  EXPECT_NE(bytes.find("FIELDS x y z t line\n"), std::string::npos);
  expect_same(s, dynobs::io::read_pcd(d.file("a.pcd")));
}

TEST(IoPcd, TruncatedBinaryIsAnError) {
  TempDir d;
  dynobs::io::write_pcd(d.file("a.pcd"), random_scan(10, 5));
  std::string bytes = dynobs::util::read_file(d.file("a.pcd"));
  bytes.resize(bytes.size() - 5);
  write_text(d.file("cut.pcd"), bytes);
  const std::string msg = error_of([&] { dynobs::io::read_pcd(d.file("cut.pcd")); });
  EXPECT_NE(msg.find("cut.pcd: truncated binary data"), std::string::npos) << msg;
  EXPECT_NE(msg.find("10 points of 21 bytes"), std::string::npos) << msg;
}

TEST(IoPcd, TruncatedAsciiIsAnError) {
  TempDir d;
  write_text(d.file("a.pcd"),
             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\nDATA ascii\n1 2 3\n");
  const std::string msg = error_of([&] { dynobs::io::read_pcd(d.file("a.pcd")); });
  EXPECT_NE(msg.find("a.pcd: truncated ascii data: expected 3 points, got 1"), std::string::npos)
      << msg;
}

TEST(IoPcd, BadHeadersNameTheFileAndProblem) {
  TempDir d;
  auto err = [&](const std::string& text) {
    write_text(d.file("h.pcd"), text);
    return error_of([&] { dynobs::io::read_pcd(d.file("h.pcd")); });
  };
  const std::string tail = "WIDTH 1\nHEIGHT 1\nPOINTS 1\n";
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n" + tail + "DATA lzma\n")
                .find("h.pcd: bad PCD header: DATA 'lzma'"),
            std::string::npos);
  EXPECT_NE(err("FIELDS x y\nSIZE 4 4\nTYPE F F\n" + tail + "DATA ascii\n1 2\n")
                .find("h.pcd: missing field x, y or z"),
            std::string::npos);
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4\nTYPE F F F\n" + tail + "DATA ascii\n1 2 3\n")
                .find("h.pcd: bad PCD header: FIELDS has 3 names but SIZE 2"),
            std::string::npos);
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\n" + tail + "DATA ascii\n1 2 3\n")
                .find("unsupported TYPE/SIZE F/3"),
            std::string::npos);
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n" + tail).find("no DATA line"),
            std::string::npos);
  EXPECT_NE(err("").find("h.pcd: empty file"), std::string::npos);
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 1\nDATA ascii\n1 2 3\n")
                .find("POINTS 1 but WIDTH*HEIGHT 2"),
            std::string::npos);
  EXPECT_NE(err("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n" + tail + "DATA ascii\n1 2 q\n")
                .find("field 'z': expected a number, got 'q'"),
            std::string::npos);
}

TEST(IoPcd, GeneralCloudWithNamedIntFields) {
  TempDir d;
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  dynobs::io::write_pcd_labels(d.file("l.pcd"), pts,
                               {{"stage_label", {0, 2, 4}}, {"cluster", {-1, 7, 7}}});
  const dynobs::io::PcdCloud c = dynobs::io::read_pcd_cloud(d.file("l.pcd"));
  ASSERT_EQ(c.points.size(), 3u);
  ASSERT_NE(c.find("cluster"), nullptr);
  EXPECT_EQ(c.find("cluster")->values, (std::vector<double>{-1, 7, 7}));
  EXPECT_EQ(c.find("stage_label")->type, 'I');
  EXPECT_EQ(c.find("stage_label")->values, (std::vector<double>{0, 2, 4}));
  // Values that do not fit the declared type are refused before anything is written.
  dynobs::io::PcdCloud bad;
  bad.points = pts;
  bad.fields.push_back({"u8", 'U', 1, {0, 256, 1}});
  EXPECT_THROW(dynobs::io::write_pcd_cloud(d.file("bad.pcd"), bad), std::invalid_argument);
  bad.fields[0] = {"x", 'I', 4, {0, 1, 2}};
  EXPECT_THROW(dynobs::io::write_pcd_cloud(d.file("bad.pcd"), bad), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(d.file("bad.pcd")));
}

namespace {

std::string bytes_of(const void* p, std::size_t n) {
  return std::string(static_cast<const char*>(p), n);
}

}  // namespace

TEST(IoPcd, ReadsPclBinaryCompressed) {
  // Two points, FIELDS x y z label. PCL stores the fields one after another (x0 x1 y0 y1 z0 z1
  // l0 l1, 32 bytes) and LZF-compresses them. Hand-made LZF stream: a literal run of x0 (control
  // 3 = 4 bytes), a back reference repeating those 4 bytes for x1 (control (4-2)<<5 = 0x40,
  // distance byte 3 = 4 - 1), then a literal run of the remaining 24 bytes (control 23).
  const float x = 1.5f, y[2] = {2.f, -3.f}, z[2] = {0.25f, 4.f};
  const std::int32_t label[2] = {7, -1};
  const std::string rest = bytes_of(y, 8) + bytes_of(z, 8) + bytes_of(label, 8);
  const std::string lzf = std::string(1, '\x03') + bytes_of(&x, 4) + "\x40\x03" +
                          std::string(1, static_cast<char>(23)) + rest;
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(lzf.size()), 32u};
  const std::string header =
      "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F I\nCOUNT 1 1 1 1\nWIDTH 2\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary_compressed\n";
  TempDir d;
  write_text(d.file("c.pcd"), header + bytes_of(sizes, 8) + lzf);
  const Scan s = dynobs::io::read_pcd(d.file("c.pcd"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0], Eigen::Vector3f(1.5f, 2.f, 0.25f));
  EXPECT_EQ(s.points[1], Eigen::Vector3f(1.5f, -3.f, 4.f));
  EXPECT_EQ(s.label, (std::vector<std::int32_t>{7, -1}));
  // A back reference before the start of the output is corrupt data, not a crash.
  const std::string bad_lzf = "\x40\x03" + lzf;
  const std::uint32_t bad_sizes[2] = {static_cast<std::uint32_t>(bad_lzf.size()), 32u};
  write_text(d.file("bad.pcd"), header + bytes_of(bad_sizes, 8) + bad_lzf);
  EXPECT_NE(error_of([&] {
              dynobs::io::read_pcd(d.file("bad.pcd"));
            }).find("bad.pcd: corrupt binary_compressed data"),
            std::string::npos);
  // A compressed size beyond the end of the file is truncation.
  write_text(d.file("cut.pcd"), header + bytes_of(sizes, 8) + lzf.substr(0, 10));
  EXPECT_NE(error_of([&] {
              dynobs::io::read_pcd(d.file("cut.pcd"));
            }).find("cut.pcd: truncated binary_compressed data"),
            std::string::npos);
}

TEST(IoPcd, DamagedFilesThrowAndNeverCrash) {
  // Truncations and byte flips of valid files (binary, ascii, compressed): read_pcd must either
  // succeed or throw a std::exception; never crash or hang. Fixed seed.
  TempDir d;
  const Scan s = random_scan(40, 8);
  dynobs::io::write_pcd(d.file("b.pcd"), s);
  dynobs::io::write_pcd(d.file("a.pcd"), s, PcdEncoding::Ascii);
  const std::vector<std::string> originals = {dynobs::util::read_file(d.file("b.pcd")),
                                              dynobs::util::read_file(d.file("a.pcd"))};
  std::mt19937 rng(99);
  int threw = 0, read = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bytes = originals[static_cast<std::size_t>(trial % 2)];
    std::uniform_int_distribution<std::size_t> at(0, bytes.size() - 1);
    if (trial % 4 < 2) {
      bytes.resize(at(rng));
    } else {
      for (int k = 0; k < 3; ++k)
        bytes[std::min(at(rng), std::size_t{300})] = static_cast<char>(rng());
    }
    write_text(d.file("m.pcd"), bytes);
    try {
      (void)dynobs::io::read_pcd(d.file("m.pcd"));
      ++read;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("m.pcd"), std::string::npos) << e.what();
      ++threw;
    }
  }
  EXPECT_GT(threw, 100);  // most damage is detected
  EXPECT_EQ(threw + read, 400);
}

TEST(IoPcd, FailingWriterLeavesNoPartialFile) {
  TempDir d;
  dynobs::Scan scan;
  scan.points.assign(3, Eigen::Vector3f(1, 2, 3));
  scan.time.assign(2, 0.f);  // wrong size: the writer must throw
  EXPECT_THROW(dynobs::io::write_pcd(d.file("f.pcd"), scan), std::invalid_argument);
  EXPECT_TRUE(d.entries().empty());
}

TEST(IoPcd, BinaryCompressedWrittenByPclRoundTrips) {
  // PCL's own writer (PcdEncoding::BinaryCompressed is pcl::PCDWriter::writeBinaryCompressed)
  // and reader, on every field of a scan and on an empty one.
  TempDir d;
  const Scan s = random_scan(3000, 11);
  dynobs::io::write_pcd(d.file("c.pcd"), s, PcdEncoding::BinaryCompressed);
  const std::string bytes = dynobs::util::read_file(d.file("c.pcd"));
  EXPECT_NE(bytes.find("DATA binary_compressed\n"), std::string::npos);
  EXPECT_LT(bytes.size(), 3000u * 21u);  // compressed
  expect_same(s, dynobs::io::read_pcd(d.file("c.pcd")));
  dynobs::io::write_pcd(d.file("e.pcd"), Scan{}, PcdEncoding::BinaryCompressed);
  EXPECT_TRUE(dynobs::io::read_pcd(d.file("e.pcd")).points.empty());
  dynobs::io::write_pcd(d.file("e2.pcd"), Scan{});
  EXPECT_TRUE(dynobs::io::read_pcd(d.file("e2.pcd")).points.empty());
}

TEST(IoPcd, AbsurdSizesAreRefusedBeforeAllocating) {
  // Headers announcing more data than the file holds: refused with the sizes named, before any
  // buffer of that size exists (no std::bad_alloc, no crash).
  TempDir d;
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  write_text(d.file("big.pcd"), fields +
                                    "WIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\n"
                                    "DATA binary\n" +
                                    std::string(24, '\0'));
  EXPECT_NE(error_of([&] {
              dynobs::io::read_pcd(d.file("big.pcd"));
            }).find("big.pcd: bad PCD header: 2000000000 points of 12 bytes exceed"),
            std::string::npos);
  // n * step wraps 32 bits (the raw-size word then matches a small buffer): refused.
  const std::uint32_t wrap[2] = {4u, 0u};
  write_text(d.file("wrap.pcd"),
             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1073741824\n"
             "WIDTH 1073741824\nHEIGHT 1\nPOINTS 1073741824\n"
             "DATA binary_compressed\n" +
                 bytes_of(wrap, 8) + std::string("\x03\0\0\0\0", 5));
  EXPECT_NE(error_of([&] { dynobs::io::read_pcd(d.file("wrap.pcd")); }).find("exceed the 4 GiB"),
            std::string::npos);
  // A raw size no LZF stream of that length can produce.
  const std::uint32_t huge[2] = {5u, 120000000u};
  write_text(d.file("lzf.pcd"), fields +
                                    "WIDTH 10000000\nHEIGHT 1\nPOINTS 10000000\n"
                                    "DATA binary_compressed\n" +
                                    bytes_of(huge, 8) + std::string("\x03\0\0\0\0", 5));
  EXPECT_NE(error_of([&] { dynobs::io::read_pcd(d.file("lzf.pcd")); })
                .find("lzf.pcd: corrupt binary_compressed data: 120000000 raw bytes cannot come "
                      "from 5 compressed bytes"),
            std::string::npos);
  // PCL requires POINTS; so do we, saying so.
  write_text(d.file("np.pcd"), fields + "WIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(error_of([&] { dynobs::io::read_pcd(d.file("np.pcd")); }).find("no POINTS line"),
            std::string::npos);
}

TEST(IoPcd, AFieldNamedTwiceIsAnError) {
  // FIELDS x y z x: the second x was silently taken as x.
  TempDir d;
  write_text(d.file("h.pcd"),
             "FIELDS x y z x\nSIZE 4 4 4 4\nTYPE F F F F\nPOINTS 1\nDATA ascii\n1 2 3 4\n");
  EXPECT_NE(error_of([&] {
              dynobs::io::read_pcd(d.file("h.pcd"));
            }).find("h.pcd: bad PCD header: field 'x' is named twice in FIELDS"),
            std::string::npos);
}

// A frame without a single return (a blinded sensor, a lost second, the sky) is a frame: it is
// written and read back empty in every encoding, through the same header checks as any other.
TEST(IoPcd, AFrameWithoutPointsRoundTripsInEveryEncoding) {
  TempDir d;
  for (PcdEncoding e : {PcdEncoding::Binary, PcdEncoding::Ascii, PcdEncoding::BinaryCompressed}) {
    const std::string f = d.file("empty" + std::to_string(static_cast<int>(e)) + ".pcd");
    Scan s;
    s.label.clear();
    dynobs::io::write_pcd(f, s, e);
    const Scan back = dynobs::io::read_pcd(f);
    EXPECT_TRUE(back.points.empty()) << f;
    EXPECT_TRUE(back.time.empty()) << f;
  }
}
