#include "dynobs/io/pcd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

constexpr long kMaxFieldCount = 65536;            // COUNT of one field
constexpr std::size_t kMaxPointBytes = 1u << 20;  // bytes of one point, all fields

bool valid_type(char type, int size) {
  if (type == 'F') return size == 4 || size == 8;
  if (type == 'I' || type == 'U') return size == 1 || size == 2 || size == 4 || size == 8;
  return false;
}

// Appends `v` encoded as TYPE/SIZE (native little-endian byte order, as PCL does).
void put_binary(std::string& out, double v, char type, int size) {
  char bytes[8];
  if (type == 'F') {
    if (size == 4) {
      const float f = static_cast<float>(v);
      std::memcpy(bytes, &f, 4);
    } else {
      std::memcpy(bytes, &v, 8);
    }
  } else if (type == 'I') {
    const std::int64_t i = static_cast<std::int64_t>(v);
    if (size == 1) {
      const auto x = static_cast<std::int8_t>(i);
      std::memcpy(bytes, &x, 1);
    }
    if (size == 2) {
      const auto x = static_cast<std::int16_t>(i);
      std::memcpy(bytes, &x, 2);
    }
    if (size == 4) {
      const auto x = static_cast<std::int32_t>(i);
      std::memcpy(bytes, &x, 4);
    }
    if (size == 8) std::memcpy(bytes, &i, 8);
  } else {
    const std::uint64_t u = static_cast<std::uint64_t>(v);
    if (size == 1) {
      const auto x = static_cast<std::uint8_t>(u);
      std::memcpy(bytes, &x, 1);
    }
    if (size == 2) {
      const auto x = static_cast<std::uint16_t>(u);
      std::memcpy(bytes, &x, 2);
    }
    if (size == 4) {
      const auto x = static_cast<std::uint32_t>(u);
      std::memcpy(bytes, &x, 4);
    }
    if (size == 8) std::memcpy(bytes, &u, 8);
  }
  out.append(bytes, static_cast<std::size_t>(size));
}

double get_binary(const char* p, char type, int size) {
  if (type == 'F') {
    if (size == 4) {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    double d;
    std::memcpy(&d, p, 8);
    return d;
  }
  if (type == 'I') {
    if (size == 1) {
      std::int8_t x;
      std::memcpy(&x, p, 1);
      return x;
    }
    if (size == 2) {
      std::int16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    if (size == 4) {
      std::int32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
    std::int64_t x;
    std::memcpy(&x, p, 8);
    return static_cast<double>(x);
  }
  if (size == 1) {
    std::uint8_t x;
    std::memcpy(&x, p, 1);
    return x;
  }
  if (size == 2) {
    std::uint16_t x;
    std::memcpy(&x, p, 2);
    return x;
  }
  if (size == 4) {
    std::uint32_t x;
    std::memcpy(&x, p, 4);
    return x;
  }
  std::uint64_t x;
  std::memcpy(&x, p, 8);
  return static_cast<double>(x);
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

std::string format_value(double v, char type) {
  char buf[64];
  if (type == 'F')
    std::snprintf(buf, sizeof buf, "%.9g", v);
  else
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  return buf;
}

struct HeaderField {
  std::string name;
  char type = 'F';
  int size = 4;
  int count = 1;
  std::size_t offset = 0;  // bytes from the start of a binary point
};

// A parsed PCD file: header plus either the raw binary buffer or the ascii values as doubles.
struct PcdData {
  std::vector<HeaderField> fields;
  std::size_t n = 0;     // points in the file
  std::size_t step = 0;  // bytes per binary point
  bool binary = true;
  std::string bytes;  // whole file (binary data starts at data_pos)
  std::size_t data_pos = 0;
  std::vector<std::vector<double>> ascii;  // [field][point], first element of each field
  int ix = -1, iy = -1, iz = -1;

  double value(std::size_t k, std::size_t i) const {
    if (!binary) return ascii[k][i];
    return get_binary(bytes.data() + data_pos + i * step + fields[k].offset, fields[k].type,
                      fields[k].size);
  }
  int find(const std::string& name) const {
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (fields[k].name == name) return static_cast<int>(k);
    return -1;
  }
  // Indices of points whose x, y, z are all finite (PCL marks invalid points with NaN).
  std::vector<std::size_t> valid_points() const {
    std::vector<std::size_t> keep;
    keep.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(value(ix, i)) && std::isfinite(value(iy, i)) && std::isfinite(value(iz, i)))
        keep.push_back(i);
    return keep;
  }
};

[[noreturn]] void bad(const std::string& path, const std::string& msg) {
  throw std::runtime_error(path + ": " + msg);
}

long parse_long(const std::string& path, const std::string& key, const std::string& s) {
  const long v = text::to_int<long>(s).value_or(-1);
  if (v < 0 || v > 2147483647L)
    bad(path, "bad PCD header: " + key + " expects an integer 0..2147483647, got '" + s + "'");
  return v;
}

// LZF decompression (the codec of PCL's binary_compressed): control byte c < 32 copies c + 1
// literal bytes; otherwise a back reference of length (c >> 5) + 2 (7: plus the next byte) at
// distance ((c & 31) << 8) + next byte + 1. Every bound is checked.
std::string lzf_decompress(const std::string& path, const char* in, std::size_t in_size,
                           std::size_t out_size) {
  std::string out(out_size, '\0');
  std::size_t ip = 0, op = 0;
  auto corrupt = [&]() {
    bad(path, "corrupt binary_compressed data at compressed byte " + std::to_string(ip));
  };
  while (ip < in_size) {
    const unsigned ctrl = static_cast<unsigned char>(in[ip++]);
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (ip + len > in_size || op + len > out_size) corrupt();
      std::memcpy(&out[op], in + ip, len);
      ip += len;
      op += len;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_size) corrupt();
        len += static_cast<unsigned char>(in[ip++]);
      }
      if (ip >= in_size) corrupt();
      const std::size_t back = ((ctrl & 0x1fu) << 8) + static_cast<unsigned char>(in[ip++]) + 1;
      len += 2;
      if (back > op || op + len > out_size) corrupt();
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];  // may overlap
    }
  }
  if (op != out_size)
    bad(path, "binary_compressed data decompresses to " + std::to_string(op) +
                  " bytes, header "
                  "announces " +
                  std::to_string(out_size));
  return out;
}

PcdData load_pcd(const std::string& path) {
  PcdData out;
  out.bytes = util::read_file(path);
  const std::string& data = out.bytes;
  std::vector<HeaderField> fields;
  std::vector<std::string> sizes, types, counts;
  long width = -1, height = -1, points = -1;
  std::string encoding;
  std::size_t pos = 0;
  int line_no = 0;
  while (encoding.empty()) {
    if (pos >= data.size())
      bad(path, fields.empty() && line_no == 0 ? "empty file (expected a PCD header)"
                                               : "bad PCD header: no DATA line");
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) nl = data.size();
    std::string line = data.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> vals = text::split_words(line);
    if (vals.empty() || vals[0][0] == '#') continue;
    const std::string key = vals[0];
    vals.erase(vals.begin());
    const std::string where = "bad PCD header line " + std::to_string(line_no) + ": ";
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      for (const auto& v : vals) fields.push_back(HeaderField{v});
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
      if (vals.size() != 1) bad(path, where + "DATA expects ascii or binary");
      encoding = vals[0];
    } else {
      bad(path, where + "unknown keyword '" + key + "'");
    }
  }
  if (encoding != "binary" && encoding != "ascii" && encoding != "binary_compressed")
    bad(path,
        "bad PCD header: DATA '" + encoding + "' (expected ascii, binary or binary_compressed)");
  if (fields.empty()) bad(path, "bad PCD header: no FIELDS");
  if (sizes.size() != fields.size() || types.size() != fields.size())
    bad(path, "bad PCD header: FIELDS has " + std::to_string(fields.size()) + " names but SIZE " +
                  std::to_string(sizes.size()) + " and TYPE " + std::to_string(types.size()));
  if (!counts.empty() && counts.size() != fields.size())
    bad(path, "bad PCD header: COUNT has " + std::to_string(counts.size()) + " entries for " +
                  std::to_string(fields.size()) + " fields");
  std::size_t step = 0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    HeaderField& f = fields[k];
    f.size = static_cast<int>(parse_long(path, "SIZE", sizes[k]));
    if (types[k].size() != 1) bad(path, "bad PCD header: TYPE '" + types[k] + "'");
    f.type = types[k][0];
    f.count = counts.empty() ? 1 : static_cast<int>(parse_long(path, "COUNT", counts[k]));
    if (!valid_type(f.type, f.size))
      bad(path, "bad PCD header: field '" + f.name + "' has unsupported TYPE/SIZE " + types[k] +
                    "/" + sizes[k]);
    if (f.count < 1) bad(path, "bad PCD header: field '" + f.name + "' has COUNT 0");
    for (std::size_t j = 0; j < k; ++j)
      if (fields[j].name == f.name)
        bad(path, "bad PCD header: field '" + f.name + "' is named twice in FIELDS");
    if (f.count > kMaxFieldCount)
      bad(path, "bad PCD header: field '" + f.name + "' has COUNT " + counts[k] + " (at most " +
                    std::to_string(kMaxFieldCount) + ")");
    f.offset = step;
    step += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
  }
  // Bounded, with the point count below, so that n * step (< 2^31 * 2^20) cannot overflow.
  if (step > kMaxPointBytes)
    bad(path, "bad PCD header: " + std::to_string(step) + " bytes per point (at most " +
                  std::to_string(kMaxPointBytes) + ")");
  if (points < 0) {
    if (width < 0) bad(path, "bad PCD header: neither POINTS nor WIDTH given");
    points = width * (height < 0 ? 1 : height);
  } else if (width >= 0 && width * (height < 0 ? 1 : height) != points) {
    bad(path, "bad PCD header: POINTS " + std::to_string(points) + " but WIDTH*HEIGHT " +
                  std::to_string(width * (height < 0 ? 1 : height)));
  }
  if (points > 2147483647L)
    bad(path,
        "bad PCD header: WIDTH*HEIGHT " + std::to_string(points) + " points (at most 2147483647)");
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (fields[k].name == "x") ix = static_cast<int>(k);
    if (fields[k].name == "y") iy = static_cast<int>(k);
    if (fields[k].name == "z") iz = static_cast<int>(k);
  }
  if (ix < 0 || iy < 0 || iz < 0) bad(path, "missing field x, y or z (fields required: x y z)");

  const std::size_t n = static_cast<std::size_t>(points);
  std::vector<std::vector<double>> values;  // ascii only: first element of each field
  if (encoding == "binary") {
    const std::size_t have = data.size() >= pos ? data.size() - pos : 0;
    if (have / (step ? step : 1) < n)
      bad(path, "truncated binary data: " + std::to_string(n) + " points of " +
                    std::to_string(step) + " bytes need " + std::to_string(n * step) +
                    " bytes, file has " + std::to_string(have));
    out.data_pos = pos;
  } else if (encoding == "binary_compressed") {
    // PCL layout: uint32 compressed size, uint32 raw size, LZF data of the fields one after the
    // other (all points' field 0, then field 1, ...). Re-pack point by point like DATA binary.
    if (data.size() < pos + 8) bad(path, "truncated binary_compressed data: no size words");
    std::uint32_t csize = 0, rsize = 0;
    std::memcpy(&csize, data.data() + pos, 4);
    std::memcpy(&rsize, data.data() + pos + 4, 4);
    if (data.size() - pos - 8 < csize)
      bad(path, "truncated binary_compressed data: " + std::to_string(csize) +
                    " compressed bytes announced, file has " +
                    std::to_string(data.size() - pos - 8));
    if (n > rsize || static_cast<std::size_t>(rsize) != n * step)
      bad(path, "binary_compressed data: raw size " + std::to_string(rsize) + " does not hold " +
                    std::to_string(n) + " points of " + std::to_string(step) + " bytes");
    const std::string soa = lzf_decompress(path, data.data() + pos + 8, csize, rsize);
    std::string aos(n * step, '\0');
    std::size_t field_start = 0;
    for (const HeaderField& f : fields) {
      const std::size_t w = static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
      for (std::size_t i = 0; i < n; ++i)
        std::memcpy(&aos[i * step + f.offset], &soa[field_start + i * w], w);
      field_start += n * w;
    }
    out.bytes = std::move(aos);
    out.data_pos = 0;
  } else {
    out.binary = false;
    std::size_t tokens_per_point = 0;
    for (const auto& f : fields) tokens_per_point += static_cast<std::size_t>(f.count);
    values.resize(fields.size());
    for (auto& v : values) v.reserve(std::min(n, data.size()));
    std::size_t got = 0;
    while (got < n) {
      if (pos >= data.size())
        bad(path, "truncated ascii data: expected " + std::to_string(n) + " points, got " +
                      std::to_string(got));
      std::size_t nl = data.find('\n', pos);
      if (nl == std::string::npos) nl = data.size();
      const std::string line = data.substr(pos, nl - pos);
      pos = nl + 1;
      ++line_no;
      const std::vector<std::string> tok = text::split_words(line);
      if (tok.empty()) continue;
      if (tok.size() != tokens_per_point)
        bad(path, "line " + std::to_string(line_no) + ": expected " +
                      std::to_string(tokens_per_point) + " values, got " +
                      std::to_string(tok.size()));
      std::size_t t = 0;
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const auto v = text::to_double(tok[t], true);  // PCL writes "nan" for invalid points
        if (!v)
          text::fail(
              path + ": line " + std::to_string(line_no) + ": field '" + fields[k].name + "'",
              "a number", tok[t]);
        values[k].push_back(*v);
        t += static_cast<std::size_t>(fields[k].count);
      }
      ++got;
    }
  }

  out.fields = std::move(fields);
  out.n = n;
  out.step = step;
  out.ascii = std::move(values);
  out.ix = ix;
  out.iy = iy;
  out.iz = iz;
  return out;
}

// PCL's header layout (pcl::PCDWriter::generateHeader) for x y z (F4) followed by `fields`.
std::string pcd_header(const std::vector<PcdField>& fields, std::size_t n, PcdEncoding encoding) {
  std::ostringstream h;
  h << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z";
  for (const auto& f : fields) h << ' ' << f.name;
  h << "\nSIZE 4 4 4";
  for (const auto& f : fields) h << ' ' << f.size;
  h << "\nTYPE F F F";
  for (const auto& f : fields) h << ' ' << f.type;
  h << "\nCOUNT 1 1 1";
  for (std::size_t k = 0; k < fields.size(); ++k) h << " 1";
  h << "\nWIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA "
    << (encoding == PcdEncoding::Binary ? "binary" : "ascii") << "\n";
  return h.str();
}

}  // namespace

const PcdField* PcdCloud::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

PcdCloud read_pcd_cloud(const std::string& path) {
  const PcdData d = load_pcd(path);
  const std::vector<std::size_t> keep = d.valid_points();
  PcdCloud cloud;
  cloud.points.reserve(keep.size());
  for (std::size_t i : keep)
    cloud.points.emplace_back(static_cast<float>(d.value(d.ix, i)),
                              static_cast<float>(d.value(d.iy, i)),
                              static_cast<float>(d.value(d.iz, i)));
  for (std::size_t k = 0; k < d.fields.size(); ++k) {
    const int ki = static_cast<int>(k);
    if (ki == d.ix || ki == d.iy || ki == d.iz || d.fields[k].name == "_") continue;  // _: padding
    PcdField f{d.fields[k].name, d.fields[k].type, d.fields[k].size, {}};
    f.values.reserve(keep.size());
    for (std::size_t i : keep) f.values.push_back(d.value(k, i));
    cloud.fields.push_back(std::move(f));
  }
  return cloud;
}

void write_pcd_cloud(const std::string& path, const PcdCloud& cloud, PcdEncoding encoding) {
  check_cloud(path, cloud);
  const std::size_t n = cloud.points.size();
  std::string out = pcd_header(cloud.fields, n, encoding);
  if (encoding == PcdEncoding::Binary) {
    std::size_t step = 12;
    for (const auto& f : cloud.fields) step += static_cast<std::size_t>(f.size);
    out.reserve(out.size() + n * step);
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) put_binary(out, cloud.points[i][a], 'F', 4);
      for (const auto& f : cloud.fields) put_binary(out, f.values[i], f.type, f.size);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        if (a) out += ' ';
        out += format_value(cloud.points[i][a], 'F');
      }
      for (const auto& f : cloud.fields) {
        out += ' ';
        out += format_value(
            f.type == 'F' && f.size == 4 ? static_cast<float>(f.values[i]) : f.values[i], f.type);
      }
      out += '\n';
    }
  }
  util::write_file_atomic(path, out);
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
  if (encoding == PcdEncoding::Binary) {
    // Fast path, byte-identical to the generic writer: pack x y z t line [label] directly.
    std::vector<PcdField> fields = {{"t", 'F', 4, {}}, {"line", 'U', 1, {}}};
    if (!scan.label.empty()) fields.push_back({"label", 'I', 4, {}});
    std::string out = pcd_header(fields, n, encoding);
    const std::size_t head = out.size(), step = scan.label.empty() ? 17 : 21;
    out.resize(head + n * step);
    char* p = out.data() + head;
    for (std::size_t i = 0; i < n; ++i, p += step) {
      const float xyzt[4] = {scan.points[i].x(), scan.points[i].y(), scan.points[i].z(),
                             scan.time.empty() ? 0.0f : scan.time[i]};
      std::memcpy(p, xyzt, 16);
      p[16] = static_cast<char>(scan.line.empty() ? 0 : scan.line[i]);
      if (!scan.label.empty()) std::memcpy(p + 17, &scan.label[i], 4);
    }
    util::write_file_atomic(path, out);
    return;
  }
  PcdCloud c;
  c.points = scan.points;
  PcdField t{"t", 'F', 4, std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < scan.time.size(); ++i) t.values[i] = scan.time[i];
  PcdField line{"line", 'U', 1, std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < scan.line.size(); ++i) line.values[i] = scan.line[i];
  c.fields.push_back(std::move(t));
  c.fields.push_back(std::move(line));
  if (!scan.label.empty())
    c.fields.push_back(PcdField{"label", 'I', 4, {scan.label.begin(), scan.label.end()}});
  write_pcd_cloud(path, c, encoding);
}

Scan read_pcd(const std::string& path) {
  const PcdData d = load_pcd(path);
  const std::vector<std::size_t> keep = d.valid_points();
  const std::size_t n = keep.size();
  Scan s;
  s.points.resize(n);
  s.time.assign(n, 0.0f);
  s.line.assign(n, 0);
  for (std::size_t j = 0; j < n; ++j)
    s.points[j] = Eigen::Vector3f(static_cast<float>(d.value(d.ix, keep[j])),
                                  static_cast<float>(d.value(d.iy, keep[j])),
                                  static_cast<float>(d.value(d.iz, keep[j])));
  if (const int k = d.find("t"); k >= 0)
    for (std::size_t j = 0; j < n; ++j) s.time[j] = static_cast<float>(d.value(k, keep[j]));
  if (const int k = d.find("line"); k >= 0) {
    for (std::size_t j = 0; j < n; ++j) {
      const double v = d.value(k, keep[j]);
      if (!(v >= 0 && v <= 255) || std::floor(v) != v)
        bad(path, "field 'line': point " + std::to_string(keep[j]) + " has " + std::to_string(v) +
                      " (expected an integer 0..255)");
      s.line[j] = static_cast<std::uint8_t>(v);
    }
  }
  if (const int k = d.find("label"); k >= 0) {
    s.label.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double v = d.value(k, keep[j]);
      if (!(v >= std::numeric_limits<std::int32_t>::min() &&
            v <= std::numeric_limits<std::int32_t>::max()) ||
          std::floor(v) != v)
        bad(path, "field 'label': point " + std::to_string(keep[j]) + " has " + std::to_string(v) +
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
