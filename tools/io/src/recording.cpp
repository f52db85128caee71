#include "dynobs/io/recording.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/pcd.hpp"
#include "dynobs/io/tum.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"
#include "rows_util.hpp"
#include "yaml_reader.hpp"

namespace fs = std::filesystem;

namespace dynobs::io {

std::string frame_path(const std::string& dir, int frame) {
  if (frame < 0 || frame > 999999)
    throw std::invalid_argument(dir + ": frame number " + std::to_string(frame) +
                                " outside 0..999999");
  char name[32];
  std::snprintf(name, sizeof name, "%06d.pcd", frame);
  return (fs::path(dir) / "frames" / name).string();
}

Meta read_meta(const std::string& path) {
  // Strictly (a duplicate key, an alias, a second document are errors naming the line).
  const YAML::Node root = parse_yaml(read_yaml_text(path), path);
  Meta meta;
  if (root.IsNull()) return meta;
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a YAML map of key: value");
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!it->first.IsScalar())
      throw std::runtime_error(path + ":" + std::to_string(it->first.Mark().line + 1) +
                               ": expected a scalar key");
    const std::string key = it->first.Scalar();
    if (it->second.IsScalar()) {
      meta[key] = it->second.Scalar();
    } else if (it->second.IsNull()) {
      meta[key] = "";
    } else {
      YAML::Emitter e;
      e << YAML::Flow << it->second;
      meta[key] = e.c_str();
    }
  }
  return meta;
}

void write_meta(const std::string& path, const Meta& meta) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  // Numbers and booleans plain, so that YAML readers see them typed; every other text quoted
  // (a version "0.1.0" or a name "yes" stays a string).
  auto plain = [](const std::string& v) {
    if (v == "true" || v == "false") return true;
    if (v.empty() || v.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    return text::to_double(v).has_value();
  };
  for (const auto& [k, v] : meta) {
    e << YAML::Key << k << YAML::Value;
    if (plain(v))
      e << v;
    else
      e << YAML::DoubleQuoted << v;
  }
  e << YAML::EndMap;
  if (!e.good()) throw std::invalid_argument(path + ": cannot emit YAML: " + e.GetLastError());
  util::write_file_atomic(path, std::string(e.c_str()) + "\n");
}

std::vector<FrameInfo> read_frame_index(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t c_frame = t.column("frame"), c_stamp = t.column("stamp");
  const long c_points = detail::optional_column(t, "points");
  std::vector<FrameInfo> out;
  out.reserve(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    FrameInfo f;
    f.frame = detail::get_int32(t, r, c_frame);
    if (f.frame < 0 || f.frame > 999999) t.fail(r, c_frame, "a frame number 0..999999");
    if (!out.empty() && f.frame <= out.back().frame)
      t.fail(r, c_frame, "a frame number greater than " + std::to_string(out.back().frame));
    f.stamp = t.get_double(r, c_stamp);
    if (c_points >= 0) {
      f.points = t.get_int(r, static_cast<std::size_t>(c_points));
      if (f.points < 0) t.fail(r, static_cast<std::size_t>(c_points), "a count >= 0");
    }
    out.push_back(f);
  }
  return out;
}

void write_frame_index(const std::string& path, const std::vector<FrameInfo>& frames) {
  std::string out = "frame,stamp,points\n";
  for (const FrameInfo& f : frames)
    out += std::to_string(f.frame) + "," + format_exact(f.stamp) + "," + std::to_string(f.points) +
           "\n";
  util::write_file_atomic(path, out);
}

// ---------------------------------------------------------------- writer

RecordingWriter::RecordingWriter(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / "frames", ec);
  if (ec)
    throw std::runtime_error(dir_ + ": cannot create recording directory (" + ec.message() + ")");
}

RecordingWriter::~RecordingWriter() {
  if (finished_) return;
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; the frames are on disk and listable without frames.csv.
  }
}

void RecordingWriter::write_frame(const Scan& scan) {
  if (!frames_.empty() && scan.index <= frames_.back().frame)
    throw std::invalid_argument(dir_ + ": frame " + std::to_string(scan.index) +
                                " written after frame " + std::to_string(frames_.back().frame) +
                                " (frame numbers must increase)");
  write_pcd(frame_path(dir_, scan.index), scan);
  frames_.push_back(FrameInfo{scan.index, scan.stamp, static_cast<long>(scan.points.size())});
  finished_ = false;
}

void RecordingWriter::write_cloud_frame(int index, double stamp, const PcdCloud& cloud) {
  if (!frames_.empty() && index <= frames_.back().frame)
    throw std::invalid_argument(dir_ + ": frame " + std::to_string(index) +
                                " written after frame " + std::to_string(frames_.back().frame) +
                                " (frame numbers must increase)");
  write_pcd_cloud(frame_path(dir_, index), cloud);
  frames_.push_back(FrameInfo{index, stamp, static_cast<long>(cloud.points.size())});
  finished_ = false;
}

void RecordingWriter::write_poses(const std::vector<Pose>& poses) {
  write_tum((fs::path(dir_) / "poses.txt").string(), poses);
}

void RecordingWriter::write_gt(const std::vector<GtRow>& rows) {
  io::write_gt((fs::path(dir_) / "gt.csv").string(), rows);
}

void RecordingWriter::write_meta(const Meta& meta) {
  io::write_meta((fs::path(dir_) / "meta.yaml").string(), meta);
}

void RecordingWriter::finish() {
  write_frame_index((fs::path(dir_) / "frames.csv").string(), frames_);
  finished_ = true;
}

// ---------------------------------------------------------------- reader

bool livox_tag_is_noise(unsigned tag) {
  const unsigned spatial = tag & 3u, intensity = (tag >> 2) & 3u;
  return spatial == 1 || spatial == 2 || intensity == 1 || intensity == 2;
}

RecordingReader::RecordingReader(std::string dir, ReadOptions options)
    : dir_(std::move(dir)), options_(std::move(options)) {
  open_frames();
  decide_period_and_time();
}

void RecordingReader::decide_period_and_time() {
  if (auto it = meta_.find("frame_period"); it != meta_.end()) {
    const auto v = text::to_double(it->second);
    if (!v || !(*v > 0))
      throw std::runtime_error(dir_ + "/meta.yaml: frame_period: expected a number > 0, got '" +
                               it->second + "'");
    period_ = *v;
  } else if (frames_.size() >= 2) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < frames_.size(); ++i)
      steps.push_back((frames_[i].stamp - frames_[i - 1].stamp) /
                      (frames_[i].frame - frames_[i - 1].frame));
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    if (steps[steps.size() / 2] > 0) period_ = steps[steps.size() / 2];
  }
  std::vector<PcdCloud> sample;
  std::vector<double> stamps;
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < std::min<std::size_t>(3, frames_.size()); ++i) {
    paths.push_back(frame_path(dir_, frames_[i].frame));
    sample.push_back(read_pcd_cloud(paths.back()));
    stamps.push_back(frames_[i].stamp);
  }
  // A non-finite time in a sample frame is an error naming that frame's own file (the decision
  // below names the first frame's).
  std::string field;
  if (options_.time_field) {
    if (options_.time_field->name != "none") field = options_.time_field->name;
  } else if (!sample.empty()) {
    for (const std::string& name : time_field_names())
      if (sample.front().find(name)) {
        field = name;
        break;
      }
  }
  for (std::size_t k = 0; k < sample.size() && !field.empty(); ++k)
    if (const PcdField* f = sample[k].find(field))
      for (std::size_t j = 0; j < f->values.size(); ++j)
        if (!std::isfinite(f->values[j]))
          throw std::runtime_error(paths[k] + ": time field '" + field + "': point " +
                                   std::to_string(j) + " has a non-finite time");
  time_ = decide_time_decoding(sample, stamps, period_, options_.time_field,
                               frame_path(dir_, frames_.empty() ? 0 : frames_.front().frame));
  notes_.push_back(time_.summary);
}

void RecordingReader::open_frames() {
  const fs::path d(dir_);
  if (!fs::is_directory(d))
    throw std::runtime_error(dir_ + ": not a recording directory (missing)");
  if (!fs::is_directory(d / "frames"))
    throw std::runtime_error(dir_ + ": missing frames/ directory (frames/NNNNNN.pcd)");
  const fs::path poses = d / "poses.txt";
  if (!fs::exists(poses)) throw std::runtime_error(dir_ + ": missing poses.txt (TUM sensor poses)");
  if (fs::exists(d / "meta.yaml")) meta_ = read_meta((d / "meta.yaml").string());
  poses_ = read_tum(poses.string());

  const fs::path index = d / "frames.csv";
  if (fs::exists(index)) {
    frames_ = read_frame_index(index.string());
    for (const FrameInfo& f : frames_)
      if (!fs::exists(frame_path(dir_, f.frame)))
        throw std::runtime_error(index.string() + ": lists frame " + std::to_string(f.frame) +
                                 " but " + frame_path(dir_, f.frame) + " is missing");
    return;
  }
  auto it = meta_.find("frame_period");
  if (it == meta_.end())
    throw std::runtime_error(dir_ +
                             ": no frames.csv, and meta.yaml has no frame_period to time the "
                             "frames with");
  auto number = [&](const std::string& key, const std::string& s) {
    const auto v = text::to_double(s);
    if (!v)
      throw std::runtime_error(dir_ + "/meta.yaml: " + key + ": expected a number, got '" + s +
                               "'");
    return *v;
  };
  const double period = number("frame_period", it->second);
  if (!(period > 0)) throw std::runtime_error(dir_ + "/meta.yaml: frame_period must be > 0");
  const double start = meta_.count("start_time") ? number("start_time", meta_.at("start_time")) : 0;
  for (const auto& entry : fs::directory_iterator(d / "frames")) {
    if (entry.path().extension() != ".pcd") continue;
    const std::string stem = entry.path().stem().string();
    if (stem.empty() || stem.size() > 6 ||
        stem.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const int frame = *text::to_int<int>(stem);  // at most 6 digits
    frames_.push_back(FrameInfo{frame, start + frame * period, -1});
  }
  std::sort(frames_.begin(), frames_.end(),
            [](const FrameInfo& a, const FrameInfo& b) { return a.frame < b.frame; });
}

Scan RecordingReader::frame(std::size_t i) const {
  if (i >= frames_.size())
    throw std::out_of_range(dir_ + ": frame index " + std::to_string(i) +
                            " >= " + std::to_string(frames_.size()) + " frames");
  const FrameInfo& f = frames_[i];
  const std::string path = frame_path(dir_, f.frame);
  if (f.points > kMaxFramePoints)
    throw std::runtime_error(path + ": frames.csv says " + std::to_string(f.points) +
                             " points, more than a frame may hold (" +
                             std::to_string(kMaxFramePoints) + ")");
  const PcdCloud cloud = read_pcd_cloud(path);
  if (f.points >= 0 && static_cast<long>(cloud.points.size()) != f.points)
    throw std::runtime_error(path + ": has " + std::to_string(cloud.points.size()) +
                             " valid points but frames.csv says " + std::to_string(f.points));
  return scan_of(cloud, f, path);
}

Scan RecordingReader::scan_of(const PcdCloud& c, const FrameInfo& f,
                              const std::string& path) const {
  const std::size_t n = c.points.size();
  const std::vector<float> time = decode_times(c, f.stamp, period_, time_, path);
  const PcdField* line = c.find("line");
  const PcdField* label = c.find("label");
  const PcdField* tag = options_.keep_noise ? nullptr : c.find("tag");
  auto integer = [&](const PcdField& field, std::size_t j, double lo, double hi) {
    const double v = field.values[j];
    if (!(v >= lo && v <= hi) || std::floor(v) != v)
      throw std::runtime_error(path + ": field '" + field.name + "': point " + std::to_string(j) +
                               " has " + std::to_string(v) + " (expected an integer " +
                               std::to_string(static_cast<long long>(lo)) + ".." +
                               std::to_string(static_cast<long long>(hi)) + ")");
    return v;
  };
  Scan s;
  s.index = f.frame;
  s.stamp = f.stamp;
  s.points.reserve(n);
  s.time.reserve(n);
  s.line.reserve(n);
  if (label) s.label.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    if (!options_.keep_zero_points && c.points[j].isZero()) {
      ++dropped_zero_;
      continue;
    }
    if (tag && livox_tag_is_noise(static_cast<unsigned>(integer(*tag, j, 0, 255)))) {
      ++dropped_noise_;
      continue;
    }
    s.points.push_back(c.points[j]);
    s.time.push_back(time[j]);
    s.line.push_back(line ? static_cast<std::uint8_t>(integer(*line, j, 0, 255)) : 0);
    if (label)
      s.label.push_back(static_cast<std::int32_t>(integer(*label, j, -2147483648.0, 2147483647.0)));
  }
  return s;
}

std::vector<int> RecordingReader::dropped_frames() const {
  std::vector<int> out;
  for (std::size_t i = 1; i < frames_.size(); ++i)
    for (int k = frames_[i - 1].frame + 1; k < frames_[i].frame; ++k) out.push_back(k);
  return out;
}

bool RecordingReader::has_gt() const {
  return fs::exists(fs::path(dir_) / "gt.csv");
}

std::vector<GtRow> RecordingReader::gt() const {
  const fs::path p = fs::path(dir_) / "gt.csv";
  if (!fs::exists(p)) throw std::runtime_error(dir_ + ": missing gt.csv (ground truth)");
  return read_gt(p.string());
}

}  // namespace dynobs::io
