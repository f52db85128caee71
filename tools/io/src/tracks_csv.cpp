#include "dynobs/io/tracks_csv.hpp"

#include <limits>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "quaternion_util.hpp"
#include "rows_util.hpp"

namespace dynobs::io {

const char* const kTracksHeader = "frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz";

bool parse_object_label(const std::string& text, ObjectLabel& label) {
  for (ObjectLabel l : {ObjectLabel::Dynamic, ObjectLabel::Uncertain, ObjectLabel::Static}) {
    if (text == to_string(l)) {
      label = l;
      return true;
    }
  }
  return false;
}

Eigen::Quaterniond axes_to_quaternion(const Eigen::Matrix3d& axes) {
  Eigen::Matrix3d r = axes;
  if (r.determinant() < 0) r.col(2) = -r.col(2);  // same box, proper rotation
  Eigen::Quaterniond q(r);
  if (!(q.norm() > 1e-9)) return Eigen::Quaterniond::Identity();
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

std::vector<TrackRow> parse_tracks(const std::string& text, const std::string& source) {
  using namespace detail;
  const CsvTable t = CsvTable::parse(text, source);
  const std::size_t c_frame = t.column("frame"), c_id = t.column("id");
  long c_p[3], c_v[3], c_s[3];
  vec3_columns(t, "x", "y", "z", c_p);
  if (c_p[0] < 0) t.column("x");  // throws "missing column 'x'"
  vec3_columns(t, "vx", "vy", "vz", c_v);
  vec3_columns(t, "sx", "sy", "sz", c_s);
  const long c_time = optional_column(t, "time"), c_label = optional_column(t, "label");
  long c_q[4];
  quat_columns(t, c_q);
  const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<TrackRow> rows;
  rows.reserve(t.rows());
  DuplicateCheck dup;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    TrackRow row;
    row.frame = get_int32(t, r, c_frame);
    if (row.frame < 0) t.fail(r, c_frame, "a frame number >= 0");
    row.track.id = get_int32(t, r, c_id);
    dup.check(t, r, c_id, row.frame, row.track.id);
    if (c_time >= 0) row.time = t.get_double(r, static_cast<std::size_t>(c_time));
    if (c_label >= 0 &&
        !parse_object_label(t.text(r, static_cast<std::size_t>(c_label)), row.track.label))
      t.fail(r, static_cast<std::size_t>(c_label), "dynamic, uncertain or static");
    row.track.box.center = get_vec3(t, r, c_p, Eigen::Vector3d::Zero(), false);
    row.track.velocity = get_vec3(t, r, c_v, nan3, true);
    row.track.box.size = get_vec3(t, r, c_s, Eigen::Vector3d::Zero(), false);
    if (c_q[0] >= 0) {
      double q[4];
      for (int k = 0; k < 4; ++k) q[k] = t.get_double(r, static_cast<std::size_t>(c_q[k]));
      const Eigen::Quaterniond qq = with_finite_norm(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
      if (!(qq.norm() > 1e-9))
        t.fail(r, static_cast<std::size_t>(c_q[0]), "a non-zero quaternion (qw,qx,qy,qz)");
      row.track.box.axes = qq.normalized().toRotationMatrix();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<TrackRow> read_tracks(const std::string& path) {
  return parse_tracks(read_text_file(path), path);
}

std::string format_tracks(const std::vector<TrackRow>& rows) {
  using detail::put;
  std::string out = std::string(kTracksHeader) + "\n";
  for (const TrackRow& r : rows) {
    const Track& k = r.track;
    out += std::to_string(r.frame);
    put(out, r.time, 9);
    out += ',' + std::to_string(k.id) + ',' + to_string(k.label);
    for (int a = 0; a < 3; ++a) put(out, k.box.center[a], 6);
    for (int a = 0; a < 3; ++a) put(out, k.velocity[a], 6);
    const Eigen::Quaterniond q = axes_to_quaternion(k.box.axes);
    put(out, q.w(), 9);
    put(out, q.x(), 9);
    put(out, q.y(), 9);
    put(out, q.z(), 9);
    for (int a = 0; a < 3; ++a) put(out, k.box.size[a], 6);
    out += '\n';
  }
  return out;
}

void write_tracks(const std::string& path, const std::vector<TrackRow>& rows) {
  util::write_file_atomic(path, format_tracks(rows));
}

}  // namespace dynobs::io
