#include "dynobs/io/pcl_cloud.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

using Field = pcl::PCLPointField;

// The value of one field element at `p` as double (exact for every 32-bit integer).
double value_at(const std::uint8_t* p, std::uint8_t datatype) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (datatype) {
    case Field::INT8:
      return get(std::int8_t{});
    case Field::UINT8:
      return get(std::uint8_t{});
    case Field::INT16:
      return get(std::int16_t{});
    case Field::UINT16:
      return get(std::uint16_t{});
    case Field::INT32:
      return get(std::int32_t{});
    case Field::UINT32:
      return get(std::uint32_t{});
    case Field::INT64:
      return get(std::int64_t{});
    case Field::UINT64:
      return get(std::uint64_t{});
    case Field::FLOAT32:
      return get(float{});
    case Field::FLOAT64:
      return get(double{});
    default:
      return std::nan("");
  }
}

// Writes `v` as `datatype` at `p` (the value was range-checked by check_pcd_cloud).
void put_value(std::uint8_t* p, double v, std::uint8_t datatype) {
  auto put = [p](auto x) { std::memcpy(p, &x, sizeof x); };
  switch (datatype) {
    case Field::INT8:
      put(static_cast<std::int8_t>(v));
      break;
    case Field::UINT8:
      put(static_cast<std::uint8_t>(v));
      break;
    case Field::INT16:
      put(static_cast<std::int16_t>(v));
      break;
    case Field::UINT16:
      put(static_cast<std::uint16_t>(v));
      break;
    case Field::INT32:
      put(static_cast<std::int32_t>(v));
      break;
    case Field::UINT32:
      put(static_cast<std::uint32_t>(v));
      break;
    case Field::INT64:
      put(static_cast<std::int64_t>(v));
      break;
    case Field::UINT64:
      put(static_cast<std::uint64_t>(v));
      break;
    case Field::FLOAT32:
      put(static_cast<float>(v));
      break;
    default:
      put(v);
      break;
  }
}

}  // namespace

std::pair<char, int> pcd_type_of(std::uint8_t d) {
  switch (d) {
    case Field::INT8:
      return {'I', 1};
    case Field::UINT8:
      return {'U', 1};
    case Field::INT16:
      return {'I', 2};
    case Field::UINT16:
      return {'U', 2};
    case Field::INT32:
      return {'I', 4};
    case Field::UINT32:
      return {'U', 4};
    case Field::INT64:
      return {'I', 8};
    case Field::UINT64:
      return {'U', 8};
    case Field::FLOAT32:
      return {'F', 4};
    case Field::FLOAT64:
      return {'F', 8};
    default:
      throw std::invalid_argument("unknown PCL point field datatype " + std::to_string(d));
  }
}

std::uint8_t pcl_datatype_of(char type, int size) {
  for (std::uint8_t d :
       {Field::INT8, Field::UINT8, Field::INT16, Field::UINT16, Field::INT32, Field::UINT32,
        Field::INT64, Field::UINT64, Field::FLOAT32, Field::FLOAT64}) {
    const auto [t, s] = pcd_type_of(d);
    if (t == type && s == size) return d;
  }
  throw std::invalid_argument("unsupported PCD TYPE/SIZE " + std::string(1, type) + "/" +
                              std::to_string(size));
}

PcdCloud from_pcl(const pcl::PCLPointCloud2& c, const std::string& source) {
  if (c.is_bigendian) throw std::runtime_error(source + ": big-endian point data is not supported");
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  const std::size_t step = c.point_step;
  if (n > 0 &&
      (step == 0 || c.data.size() / step < n || (c.height > 1 && c.row_step < c.width * step)))
    throw std::runtime_error(source + ": point data holds " + std::to_string(c.data.size()) +
                             " bytes, too few for " + std::to_string(n) + " points of " +
                             std::to_string(step) + " bytes");
  const Field* xyz[3] = {nullptr, nullptr, nullptr};
  for (const Field& f : c.fields) {
    const auto [type, size] = pcd_type_of(f.datatype);
    (void)type;
    if (static_cast<std::size_t>(f.offset) + static_cast<std::size_t>(size) > step)
      throw std::runtime_error(source + ": field '" + f.name + "' lies outside the " +
                               std::to_string(step) + "-byte point");
    for (int a = 0; a < 3; ++a)
      if (f.name == std::string(1, static_cast<char>('x' + a))) xyz[a] = &f;
  }
  if (!xyz[0] || !xyz[1] || !xyz[2])
    throw std::runtime_error(source + ": missing field x, y or z (fields required: x y z)");
  // Point i starts at row (i / width) * row_step + (i % width) * point_step.
  auto point = [&](std::size_t i) {
    const std::size_t row = c.height > 1 ? i / c.width : 0, col = c.height > 1 ? i % c.width : i;
    return c.data.data() + row * (c.height > 1 ? c.row_step : 0) + col * step;
  };
  std::vector<std::size_t> keep;
  keep.reserve(n);
  PcdCloud out;
  out.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = point(i);
    const double x = value_at(p + xyz[0]->offset, xyz[0]->datatype),
                 y = value_at(p + xyz[1]->offset, xyz[1]->datatype),
                 z = value_at(p + xyz[2]->offset, xyz[2]->datatype);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
    // An F8 coordinate beyond the float range would become infinite: refused, never narrowed
    // (found by fuzz_pcd).
    for (int a = 0; a < 3; ++a) {
      const double v = a == 0 ? x : a == 1 ? y : z;
      if (std::abs(v) > std::numeric_limits<float>::max())
        throw std::runtime_error(source + ": point " + std::to_string(i) + ": field '" +
                                 xyz[a]->name + "' is " + text::shortest(v) +
                                 " (expected a coordinate within the 32-bit float range)");
    }
    keep.push_back(i);
    out.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  }
  for (const Field& f : c.fields) {
    if (&f == xyz[0] || &f == xyz[1] || &f == xyz[2] || f.name == "_") continue;
    if (out.find(f.name)) throw std::runtime_error(source + ": duplicate field '" + f.name + "'");
    const auto [type, size] = pcd_type_of(f.datatype);
    PcdField field{f.name, type, size, {}};
    field.values.reserve(keep.size());
    for (std::size_t i : keep) field.values.push_back(value_at(point(i) + f.offset, f.datatype));
    out.fields.push_back(std::move(field));
  }
  return out;
}

pcl::PCLPointCloud2 to_pcl(const PcdCloud& cloud) {
  pcl::PCLPointCloud2 c;
  auto add = [&c](const std::string& name, std::uint8_t datatype, int size) {
    Field f;
    f.name = name;
    f.offset = c.point_step;
    f.datatype = datatype;
    f.count = 1;
    c.fields.push_back(f);
    c.point_step += static_cast<std::uint32_t>(size);
  };
  for (const char* a : {"x", "y", "z"}) add(a, Field::FLOAT32, 4);
  for (const PcdField& f : cloud.fields) add(f.name, pcl_datatype_of(f.type, f.size), f.size);
  const std::size_t n = cloud.points.size();
  c.height = 1;
  c.width = static_cast<std::uint32_t>(n);
  c.row_step = c.point_step * c.width;
  c.is_dense = true;
  c.data.resize(static_cast<std::size_t>(c.row_step));
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = c.data.data() + i * c.point_step;
    std::memcpy(p, cloud.points[i].data(), 12);
    for (std::size_t k = 0; k < cloud.fields.size(); ++k)
      put_value(p + c.fields[k + 3].offset, cloud.fields[k].values[i], c.fields[k + 3].datatype);
  }
  return c;
}

}  // namespace dynobs::io
