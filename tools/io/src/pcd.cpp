// PCD through PCL: pcl::PCDReader reads the data (ascii, binary, binary_compressed), and
// pcl::PCDWriter's header and encoders write it. Before PCL sees a file, its header is checked
// here, strictly, so that errors name the file and the problem and so that no size announced by a
// header is allocated before the file is known to hold it.
#include "dynobs/io/pcd.hpp"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dynobs/io/pcl_cloud.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

bool valid_type(char type, int size) {
  if (type == 'F') return size == 4 || size == 8;
  if (type == 'I' || type == 'U') return size == 1 || size == 2 || size == 4 || size == 8;
  return false;
}

// Range of integers exactly representable by TYPE/SIZE (and by a double).
void int_range(char type, int size, double& lo, double& hi) {
  const double bits = 8.0 * size;
  if (type == 'I') {
    lo = -std::pow(2.0, bits - 1);
    hi = std::pow(2.0, bits - 1) - 1;
  } else {
    lo = 0;
    hi = std::pow(2.0, bits) - 1;
  }
  hi = std::min(hi, 9007199254740992.0);
  lo = std::max(lo, -9007199254740992.0);
}

void check_cloud(const std::string& path, const PcdCloud& c) {
  const std::size_t n = c.points.size();
  for (std::size_t k = 0; k < c.fields.size(); ++k) {
    const PcdField& f = c.fields[k];
    const std::string what = path + ": PCD field '" + f.name + "'";
    if (f.name.empty() || f.name.find_first_of(" \t\r\n") != std::string::npos)
      throw std::invalid_argument(path + ": PCD field name '" + f.name +
                                  "' must be non-empty without whitespace");
    if (f.name == "x" || f.name == "y" || f.name == "z")
      throw std::invalid_argument(what + ": x y z are written from `points`");
    for (std::size_t j = 0; j < k; ++j)
      if (c.fields[j].name == f.name) throw std::invalid_argument(what + ": duplicate field");
    if (!valid_type(f.type, f.size))
      throw std::invalid_argument(what + ": unsupported type " + std::string(1, f.type) +
                                  std::to_string(f.size));
    if (f.values.size() != n)
      throw std::invalid_argument(what + ": " + std::to_string(f.values.size()) + " values for " +
                                  std::to_string(n) + " points");
    if (f.type == 'F') continue;
    double lo = 0, hi = 0;
    int_range(f.type, f.size, lo, hi);
    for (std::size_t i = 0; i < n; ++i) {
      const double v = f.values[i];
      if (!(v >= lo && v <= hi) || std::floor(v) != v)
        throw std::invalid_argument(what + ": point " + std::to_string(i) + " value " +
                                    std::to_string(v) + " is not a " + std::string(1, f.type) +
                                    std::to_string(f.size) + " integer");
    }
  }
}

[[noreturn]] void bad(const std::string& path, const std::string& msg) {
  throw std::runtime_error(path + ": " + msg);
}

long parse_long(const std::string& path, const std::string& key, const std::string& s) {
  const long v = text::to_int<long>(s).value_or(-1);
  if (v < 0 || v > 2147483647L)
    bad(path, "bad PCD header: " + key + " expects an integer 0..2147483647, got '" + s + "'");
  return v;
}

// Largest raw size LZF can reach from `compressed` bytes: a 3-byte back reference copies at
// most 264 bytes (88:1); anything beyond is a damaged or crafted header.
constexpr std::size_t kLzfMaxRatio = 88;

/// What a checked PCD header announces.
struct PcdHeader {
  std::string encoding;             // ascii | binary | binary_compressed
  std::size_t points = 0;           // POINTS (= WIDTH * HEIGHT)
  std::size_t step = 0;             // bytes per binary point
  std::size_t tokens = 0;           // values per ascii point (sum of COUNT)
  std::vector<std::string> names;   // FIELDS
  std::vector<std::size_t> counts;  // COUNT of each field
  std::size_t data_pos = 0;         // first byte after the DATA line
  int data_line = 0;                // line number of the DATA line
};

// PCL's header parser does not stop at the DATA line: it goes on reading lines, skipping empty
// ones and comments, until one does not start with a header keyword, and takes any keyword line it
// meets there as part of the header (a FIELDS line inside binary data replaced the fields and made
// PCL read freed memory: found by fuzz_pcd). Data whose first lines PCL would read so is refused.
void check_after_data(const std::string& path, const std::string& data, const PcdHeader& h) {
  static const char* const kKeywords[] = {"FIELDS", "COLUMNS", "SIZE",      "TYPE",   "COUNT",
                                          "WIDTH",  "HEIGHT",  "VIEWPOINT", "POINTS", "DATA"};
  std::size_t pos = h.data_pos;
  for (int line_no = h.data_line + 1; pos < data.size(); ++line_no) {
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    const std::string_view line = std::string_view(data).substr(pos, nl - pos);
    pos = nl + 1;
    if (line.empty()) continue;
    std::size_t a = 0;
    while (a < line.size() && std::isspace(static_cast<unsigned char>(line[a]))) ++a;
    std::size_t b = a;
    while (b < line.size() && !std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    const std::string_view first = line.substr(a, b - a);
    if (!first.empty() && first[0] == '#') continue;
    if (first.substr(0, 7) == "VERSION") continue;
    for (const char* k : kKeywords)
      if (first.substr(0, std::strlen(k)) == k)
        bad(path, "line " + std::to_string(line_no) + ", after the DATA line, starts with " + k +
                      " (PCL would read it as part of the header; expected point data)");
    return;
  }
}

// Parses and checks the header in `data`, and that the data section can hold what it announces.
PcdHeader check_header(const std::string& path, const std::string& data) {
  PcdHeader h;
  std::map<std::string, int> first_line;  // header keyword -> line it was given on
  std::vector<std::string> sizes, types, counts;
  long width = -1, height = -1, points = -1;
  std::size_t pos = 0;
  int line_no = 0;
  while (h.encoding.empty()) {
    if (pos >= data.size())
      bad(path, h.names.empty() && line_no == 0 ? "empty file (expected a PCD header)"
                                                : "bad PCD header: no DATA line");
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    std::string line = data.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const std::string where = "bad PCD header line " + std::to_string(line_no) + ": ";
    // PCL skips an empty line but stops reading the header at a line of one carriage return, and
    // then dereferences the fields it never read (found by fuzz_pcd).
    if (line == "\r")
      bad(path, where + "is a lone carriage return (expected a header line or an empty line)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> vals = text::split_words(line);
    // PCL's header parser dereferences a null pointer on a line of blanks (spaces, tabs, stray
    // carriage returns) or one that starts with a blank (found by fuzz_pcd): such a line is
    // refused here, before PCL sees the file.
    if (!line.empty() && std::isspace(static_cast<unsigned char>(line[0])))
      bad(path, where + "starts with a blank (expected a keyword at the start of the line)");
    // PCL splits a header line at spaces, tabs and carriage returns in one place and at every
    // blank (vertical tab and form feed too) in another; a field name holding such a byte made its
    // reader use freed memory (found by fuzz_pcd after 1,044,650 executions). Header lines are
    // printable ASCII and tabs; comments may hold other text (UTF-8), but no control characters.
    const bool comment = !line.empty() && line[0] == '#';
    for (const char ch : line) {
      const auto u = static_cast<unsigned char>(ch);
      if (u == '\t' || (u >= 0x20 && u < 0x7f) || (comment && u >= 0x80)) continue;
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", u);
      bad(path, where + "holds byte " + hex +
                    (comment ? " (expected no control characters in a comment)"
                             : " (expected printable ASCII and tabs)"));
    }
    if (vals.empty() || vals[0][0] == '#') continue;
    const std::string key = vals[0];
    vals.erase(vals.begin());
    // PCL replaces what an earlier line of the same keyword said (a second, empty FIELDS line left
    // it no fields and it read past its buffer: found by fuzz_pcd); a repeated keyword is refused.
    const std::string canonical = key == "COLUMNS" ? "FIELDS" : key;
    if (const auto [it, fresh] = first_line.emplace(canonical, line_no); !fresh)
      bad(path, where + "repeats " + key + " (first on line " + std::to_string(it->second) +
                    "; expected each header keyword once)");
    if (vals.empty() && key != "VERSION") bad(path, where + key + " has no values");
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      h.names.insert(h.names.end(), vals.begin(), vals.end());
    } else if (key == "SIZE") {
      sizes = vals;
    } else if (key == "TYPE") {
      types = vals;
    } else if (key == "COUNT") {
      counts = vals;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (vals.size() != 1) bad(path, where + key + " expects one integer");
      const long v = parse_long(path, key, vals[0]);
      (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = v;
    } else if (key == "VIEWPOINT") {
      if (vals.size() != 7) bad(path, where + "VIEWPOINT expects 7 numbers");
    } else if (key == "DATA") {
      if (vals.size() != 1) bad(path, where + "DATA expects ascii, binary or binary_compressed");
      h.encoding = vals[0];
      h.data_line = line_no;
    } else {
      bad(path, where + "unknown keyword '" + key + "'");
    }
  }
  h.data_pos = std::min(pos, data.size());
  check_after_data(path, data, h);
  if (h.encoding != "binary" && h.encoding != "ascii" && h.encoding != "binary_compressed")
    bad(path,
        "bad PCD header: DATA '" + h.encoding + "' (expected ascii, binary or binary_compressed)");
  const std::size_t nf = h.names.size();
  if (nf == 0) bad(path, "bad PCD header: no FIELDS");
  if (sizes.size() != nf || types.size() != nf)
    bad(path, "bad PCD header: FIELDS has " + std::to_string(nf) + " names but SIZE " +
                  std::to_string(sizes.size()) + " and TYPE " + std::to_string(types.size()));
  if (!counts.empty() && counts.size() != nf)
    bad(path, "bad PCD header: COUNT has " + std::to_string(counts.size()) + " entries for " +
                  std::to_string(nf) + " fields");
  for (std::size_t k = 0; k < nf; ++k) {
    const long size = parse_long(path, "SIZE", sizes[k]);
    const long count = counts.empty() ? 1 : parse_long(path, "COUNT", counts[k]);
    if (types[k].size() != 1 || !valid_type(types[k][0], static_cast<int>(size)))
      bad(path, "bad PCD header: field '" + h.names[k] + "' has unsupported TYPE/SIZE " + types[k] +
                    "/" + sizes[k]);
    if (count < 1) bad(path, "bad PCD header: field '" + h.names[k] + "' has COUNT 0");
    for (std::size_t j = 0; j < k; ++j)
      if (h.names[j] == h.names[k])
        bad(path, "bad PCD header: field '" + h.names[k] + "' is named twice in FIELDS");
    // size <= 8 and count < 2^31: the sum over fields cannot overflow 64 bits.
    h.step += static_cast<std::size_t>(size) * static_cast<std::size_t>(count);
    h.tokens += static_cast<std::size_t>(count);
    h.counts.push_back(static_cast<std::size_t>(count));
  }
  for (const char* axis : {"x", "y", "z"})
    if (std::find(h.names.begin(), h.names.end(), axis) == h.names.end())
      bad(path, "missing field x, y or z (fields required: x y z)");
  if (points < 0) bad(path, "bad PCD header: no POINTS line (PCD v0.7 requires it)");
  if (width < 0) width = points;
  if (height < 0) height = 1;
  if (width * height != points)
    bad(path, "bad PCD header: POINTS " + std::to_string(points) + " but WIDTH*HEIGHT " +
                  std::to_string(width * height));
  h.points = static_cast<std::size_t>(points);

  // The data section must hold what the header announces before anything is allocated for it.
  // PCL indexes the point buffer with 32-bit sizes: more than 4 GiB is refused too.
  std::size_t need = 0;
  if (__builtin_mul_overflow(h.points, h.step, &need) || need > 0xffffffffu)
    bad(path, "bad PCD header: " + std::to_string(h.points) + " points of " +
                  std::to_string(h.step) + " bytes exceed the 4 GiB a PCD cloud can hold");
  const std::size_t have = data.size() - h.data_pos;
  if (h.encoding == "binary" && have < need)
    bad(path, "truncated binary data: " + std::to_string(h.points) + " points of " +
                  std::to_string(h.step) + " bytes need " + std::to_string(need) +
                  " bytes, file has " + std::to_string(have));
  if (h.encoding == "binary_compressed") {
    if (have < 8) bad(path, "truncated binary_compressed data: no size words");
    std::uint32_t csize = 0, rsize = 0;
    std::memcpy(&csize, data.data() + h.data_pos, 4);
    std::memcpy(&rsize, data.data() + h.data_pos + 4, 4);
    if (have - 8 < csize)
      bad(path, "truncated binary_compressed data: " + std::to_string(csize) +
                    " compressed bytes announced, file has " + std::to_string(have - 8));
    if (rsize != need)
      bad(path, "binary_compressed data: raw size " + std::to_string(rsize) + " does not hold " +
                    std::to_string(h.points) + " points of " + std::to_string(h.step) + " bytes");
    if (need > kLzfMaxRatio * static_cast<std::size_t>(csize) + 16)
      bad(path, "corrupt binary_compressed data: " + std::to_string(need) +
                    " raw bytes cannot come from " + std::to_string(csize) +
                    " compressed bytes (LZF expands at most 88:1)");
  }
  return h;
}

// Every ascii point line must hold `tokens` numbers ("nan" allowed: PCL's invalid points); PCL's
// own ascii reader would read a malformed value as 0 without a word.
void check_ascii_body(const std::string& path, const std::string& data, const PcdHeader& h) {
  std::size_t pos = h.data_pos, got = 0;
  int line_no = h.data_line;
  while (got < h.points) {
    if (pos >= data.size())
      bad(path, "truncated ascii data: expected " + std::to_string(h.points) + " points, got " +
                    std::to_string(got));
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    const std::vector<std::string> tok =
        text::split_words(std::string_view(data).substr(pos, nl - pos));
    pos = nl + 1;
    ++line_no;
    if (tok.empty()) continue;
    if (tok.size() != h.tokens)
      bad(path, "line " + std::to_string(line_no) + ": expected " + std::to_string(h.tokens) +
                    " values, got " + std::to_string(tok.size()));
    std::size_t t = 0;
    for (std::size_t k = 0; k < h.names.size(); ++k)
      for (std::size_t c = 0; c < h.counts[k]; ++c, ++t)
        if (!text::to_double(tok[t], true))
          text::fail(path + ": line " + std::to_string(line_no) + ": field '" + h.names[k] + "'",
                     "a number", tok[t]);
    ++got;
  }
}

// Reads a checked PCD file with PCL (its console messages silenced: the checks above speak).
pcl::PCLPointCloud2 pcl_read(const std::string& path, const std::string& encoding) {
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  if (pcl::PCDReader().read(path, cloud, origin, orientation, version) != 0)
    bad(path, "corrupt " + encoding + " data (PCL could not decode it)");
  return cloud;
}

// Writes `cloud` atomically through PCL's PCD writer in `encoding`.
void pcl_write(const std::string& path, const pcl::PCLPointCloud2& cloud, PcdEncoding encoding) {
  pcl::PCDWriter writer;
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  if (encoding == PcdEncoding::Ascii) {
    util::AtomicFile file(path);
    if (writer.writeASCII(file.temp_path(), cloud, origin, orientation, 9) != 0)
      throw std::runtime_error(path + ": PCL could not write the ascii PCD file");
    file.commit();
    return;
  }
  std::string bytes;
  if (encoding == PcdEncoding::Binary) {
    // PCL's header; the body is PCL's binary layout, the point buffer itself (writeBinary would
    // pad the file to a page and cannot write to a stream).
    bytes = writer.generateHeaderBinary(cloud, origin, orientation) + "DATA binary\n";
    bytes.append(reinterpret_cast<const char*>(cloud.data.data()), cloud.data.size());
  } else {
    std::ostringstream os;
    if (writer.writeBinaryCompressed(os, cloud, origin, orientation) != 0)
      throw std::runtime_error(path + ": PCL could not write the binary_compressed PCD file");
    bytes = os.str();
  }
  util::write_file_atomic(path, bytes);
}

// Reads `path` (checked, then through PCL) as a PcdCloud.
PcdCloud load_cloud(const std::string& path) {
  const std::string data = util::read_file(path);
  const PcdHeader h = check_header(path, data);
  if (h.encoding == "ascii") check_ascii_body(path, data, h);
  return from_pcl(pcl_read(path, h.encoding), path);
}

}  // namespace

const PcdField* PcdCloud::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

void check_pcd_cloud(const std::string& path, const PcdCloud& cloud) {
  check_cloud(path, cloud);
}

PcdCloud read_pcd_cloud(const std::string& path) {
  return load_cloud(path);
}

void write_pcd_cloud(const std::string& path, const PcdCloud& cloud, PcdEncoding encoding) {
  check_cloud(path, cloud);
  pcl_write(path, to_pcl(cloud), encoding);
}

void write_pcd(const std::string& path, const Scan& scan, PcdEncoding encoding) {
  const std::size_t n = scan.points.size();
  auto check = [&](std::size_t size, const char* what) {
    if (size != 0 && size != n)
      throw std::invalid_argument(path + ": scan has " + std::to_string(n) + " points but " +
                                  std::to_string(size) + " " + what + " values");
  };
  check(scan.time.size(), "time");
  check(scan.line.size(), "line");
  check(scan.label.size(), "label");
  // Pack x y z t line [label] straight into PCL's buffer (the same bytes as write_pcd_cloud).
  PcdCloud layout;
  layout.fields = {{"t", 'F', 4, {}}, {"line", 'U', 1, {}}};
  if (!scan.label.empty()) layout.fields.push_back({"label", 'I', 4, {}});
  pcl::PCLPointCloud2 c = to_pcl(layout);
  const std::size_t step = c.point_step;
  c.width = static_cast<std::uint32_t>(n);
  c.row_step = static_cast<std::uint32_t>(step * n);
  c.data.resize(step * n);
  std::uint8_t* p = c.data.data();
  for (std::size_t i = 0; i < n; ++i, p += step) {
    const float xyzt[4] = {scan.points[i].x(), scan.points[i].y(), scan.points[i].z(),
                           scan.time.empty() ? 0.0f : scan.time[i]};
    std::memcpy(p, xyzt, 16);
    p[16] = scan.line.empty() ? 0 : scan.line[i];
    if (!scan.label.empty()) std::memcpy(p + 17, &scan.label[i], 4);
  }
  pcl_write(path, c, encoding);
}

Scan read_pcd(const std::string& path) {
  const PcdCloud c = load_cloud(path);
  const std::size_t n = c.points.size();
  Scan s;
  s.points = c.points;
  s.time.assign(n, 0.0f);
  s.line.assign(n, 0);
  if (const PcdField* f = c.find("t"))
    for (std::size_t j = 0; j < n; ++j) {
      const double v = f->values[j];
      if (std::abs(v) > std::numeric_limits<float>::max() && std::isfinite(v))
        bad(path, "field 't': point " + std::to_string(j) + " has " + text::shortest(v) +
                      " (expected seconds within the 32-bit float range)");
      s.time[j] = static_cast<float>(v);
    }
  if (const PcdField* f = c.find("line")) {
    for (std::size_t j = 0; j < n; ++j) {
      const double v = f->values[j];
      if (!(v >= 0 && v <= 255) || std::floor(v) != v)
        bad(path, "field 'line': point " + std::to_string(j) + " has " + std::to_string(v) +
                      " (expected an integer 0..255)");
      s.line[j] = static_cast<std::uint8_t>(v);
    }
  }
  if (const PcdField* f = c.find("label")) {
    s.label.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double v = f->values[j];
      if (!(v >= std::numeric_limits<std::int32_t>::min() &&
            v <= std::numeric_limits<std::int32_t>::max()) ||
          std::floor(v) != v)
        bad(path, "field 'label': point " + std::to_string(j) + " has " + std::to_string(v) +
                      " (expected an int32)");
      s.label[j] = static_cast<std::int32_t>(v);
    }
  }
  return s;
}

void write_pcd_labels(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::pair<std::string, std::vector<std::int32_t>>>& fields,
                      PcdEncoding encoding) {
  PcdCloud c;
  c.points = points;
  for (const auto& [name, vals] : fields)
    c.fields.push_back(PcdField{name, 'I', 4, {vals.begin(), vals.end()}});
  write_pcd_cloud(path, c, encoding);
}

}  // namespace dynobs::io
