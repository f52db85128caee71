#include "dynobs/io/gt.hpp"

#include <limits>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "quaternion_util.hpp"
#include "rows_util.hpp"

namespace dynobs::io {

const char* const kGtHeader =
    "frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz";

std::vector<GtRow> parse_gt(const std::string& text, const std::string& source) {
  using namespace detail;
  const CsvTable t = CsvTable::parse(text, source);
  const std::size_t c_frame = t.column("frame"), c_id = t.column("id"),
                    c_moving = t.column("moving");
  long c_p[3], c_v[3], c_s[3];
  vec3_columns(t, "x", "y", "z", c_p);
  if (c_p[0] < 0) t.column("x");  // throws "missing column 'x'"
  vec3_columns(t, "vx", "vy", "vz", c_v);
  vec3_columns(t, "sx", "sy", "sz", c_s);
  const long c_time = optional_column(t, "time"), c_cls = optional_column(t, "class"),
             c_vis = optional_column(t, "visible_points");
  long c_q[4];
  quat_columns(t, c_q);
  const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<GtRow> rows;
  rows.reserve(t.rows());
  DuplicateCheck dup;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    GtRow row;
    GtObject& g = row.object;
    row.frame = get_int32(t, r, c_frame);
    if (row.frame < 0) t.fail(r, c_frame, "a frame number >= 0");
    g.id = get_int32(t, r, c_id);
    dup.check(t, r, c_id, row.frame, g.id);
    g.moving = t.get_bool(r, c_moving);
    if (c_time >= 0) row.time = t.get_double(r, static_cast<std::size_t>(c_time));
    if (c_cls >= 0) g.cls = t.text(r, static_cast<std::size_t>(c_cls));
    g.visible_points = std::numeric_limits<int>::max();
    if (c_vis >= 0) {
      g.visible_points = get_int32(t, r, static_cast<std::size_t>(c_vis));
      if (g.visible_points < 0) t.fail(r, static_cast<std::size_t>(c_vis), "a count >= 0");
    }
    g.center = get_vec3(t, r, c_p, Eigen::Vector3d::Zero(), false);
    g.velocity = get_vec3(t, r, c_v, nan3, true);
    g.size = get_vec3(t, r, c_s, Eigen::Vector3d::Zero(), false);
    if (c_q[0] >= 0) {
      double q[4];
      for (int k = 0; k < 4; ++k) q[k] = t.get_double(r, static_cast<std::size_t>(c_q[k]));
      g.q = with_finite_norm(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
      if (!(g.q.norm() > 1e-9))
        t.fail(r, static_cast<std::size_t>(c_q[0]), "a non-zero quaternion (qw,qx,qy,qz)");
      g.q.normalize();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<GtRow> read_gt(const std::string& path) {
  return parse_gt(read_text_file(path), path);
}

std::string format_gt(const std::vector<GtRow>& rows) {
  using detail::put;
  std::string out = std::string(kGtHeader) + "\n";
  for (const GtRow& row : rows) {
    const GtObject& g = row.object;
    check_csv_text(g.cls, "gt.csv class of id " + std::to_string(g.id));
    out += std::to_string(row.frame);
    put(out, row.time, 9);
    out += ',' + std::to_string(g.id) + ',' + g.cls + ',' + (g.moving ? "1" : "0") + ',' +
           std::to_string(g.visible_points);
    for (int a = 0; a < 3; ++a) put(out, g.center[a], 6);
    for (int a = 0; a < 3; ++a) put(out, g.velocity[a], 6);
    const Eigen::Quaterniond q = g.q.normalized();
    put(out, q.w(), 9);
    put(out, q.x(), 9);
    put(out, q.y(), 9);
    put(out, q.z(), 9);
    for (int a = 0; a < 3; ++a) put(out, g.size[a], 6);
    out += '\n';
  }
  return out;
}

void write_gt(const std::string& path, const std::vector<GtRow>& rows) {
  util::write_file_atomic(path, format_gt(rows));
}

}  // namespace dynobs::io
