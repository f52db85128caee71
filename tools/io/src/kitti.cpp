#include "dynobs/io/kitti.hpp"

#include <cstring>
#include <stdexcept>

#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::io {

namespace {

// A 3x4 row-major matrix from 12 words; throws naming `where`.
Eigen::Isometry3d matrix_of(const std::vector<std::string>& words, std::size_t first,
                            const std::string& where) {
  if (words.size() != first + 12)
    throw std::runtime_error(where + ": expected 12 numbers (a 3x4 matrix), got " +
                             std::to_string(words.size() - first));
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int k = 0; k < 12; ++k) {
    const auto v = text::to_double(words[first + static_cast<std::size_t>(k)]);
    if (!v) text::fail(where, "a number", words[first + static_cast<std::size_t>(k)]);
    m(k / 4, k % 4) = *v;
  }
  Eigen::Isometry3d out;
  out.matrix() = m;
  return out;
}

std::vector<std::string> lines_of(const std::string& path) {
  return text::split(util::read_file(path), '\n');
}

}  // namespace

PcdCloud read_kitti_scan(const std::string& path) {
  const std::string bytes = util::read_file(path);
  if (bytes.size() % 16 != 0)
    throw std::runtime_error(path + ": " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of points (16 bytes: x y z remission)");
  const std::size_t n = bytes.size() / 16;
  PcdCloud c;
  c.points.resize(n);
  PcdField remission{"remission", 'F', 4, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    float v[4];
    std::memcpy(v, bytes.data() + 16 * i, 16);
    c.points[i] = Eigen::Vector3f(v[0], v[1], v[2]);
    remission.values[i] = v[3];
  }
  c.fields.push_back(std::move(remission));
  return c;
}

std::vector<std::uint32_t> read_kitti_labels(const std::string& path) {
  const std::string bytes = util::read_file(path);
  if (bytes.size() % 4 != 0)
    throw std::runtime_error(path + ": " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of uint32 labels");
  std::vector<std::uint32_t> out(bytes.size() / 4);
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path) {
  std::vector<Eigen::Isometry3d> out;
  int line = 0;
  for (const std::string& l : lines_of(path)) {
    ++line;
    const auto words = text::split_words(l);
    if (words.empty()) continue;
    out.push_back(matrix_of(words, 0, text::location(path, line)));
  }
  return out;
}

Eigen::Isometry3d read_kitti_calib_tr(const std::string& path) {
  int line = 0;
  for (const std::string& l : lines_of(path)) {
    ++line;
    const auto words = text::split_words(l);
    if (!words.empty() && words[0] == "Tr:") return matrix_of(words, 1, text::location(path, line));
  }
  throw std::runtime_error(path + ": no 'Tr:' line (the velodyne -> camera 0 calibration)");
}

std::vector<double> read_kitti_times(const std::string& path) {
  std::vector<double> out;
  int line = 0;
  for (const std::string& l : lines_of(path)) {
    ++line;
    const auto t = text::trim(l);
    if (t.empty()) continue;
    const auto v = text::to_double(t);
    if (!v) text::fail(text::location(path, line), "a time in seconds", t);
    out.push_back(*v);
  }
  return out;
}

bool kitti_is_moving(std::uint32_t label) {
  const std::uint32_t c = label & 0xffffu;
  return c >= 252 && c <= 259;
}

bool kitti_is_ground(std::uint32_t label) {
  switch (label & 0xffffu) {
    case 40:
    case 44:
    case 48:
    case 49:
    case 60:
    case 72:
      return true;
    default:
      return false;
  }
}

std::string kitti_class_name(std::uint32_t label) {
  static const char* names[] = {"moving-car",          "moving-bicyclist",    "moving-person",
                                "moving-motorcyclist", "moving-on-rails",     "moving-bus",
                                "moving-truck",        "moving-other-vehicle"};
  return kitti_is_moving(label) ? names[(label & 0xffffu) - 252] : "";
}

}  // namespace dynobs::io
