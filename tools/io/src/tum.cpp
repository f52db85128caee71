#include "dynobs/io/tum.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "dynobs/util/text.hpp"
#include "quaternion_util.hpp"

namespace dynobs::io {

std::vector<Pose> parse_tum(const std::string& data, const std::string& source) {
  static const char* kNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  std::vector<Pose> poses;
  std::istringstream in(data);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> tok = text::split_words(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    const std::string where = text::location(source, line_no) + ": ";
    if (poses.size() == kMaxTumPoses)
      throw std::runtime_error(where + "more than " + std::to_string(kMaxTumPoses) +
                               " poses (the limit of a TUM file)");
    if (tok.size() != 8)
      throw std::runtime_error(where + "expected 8 fields (timestamp tx ty tz qx qy qz qw), got " +
                               std::to_string(tok.size()));
    double v[8];
    for (int k = 0; k < 8; ++k) {
      const auto x = text::to_double(tok[k]);
      if (!x) text::fail(where + "field '" + kNames[k] + "'", "a number", tok[k]);
      v[k] = *x;
    }
    Pose p;
    p.t = v[0];
    p.p = Eigen::Vector3d(v[1], v[2], v[3]);
    p.q = detail::with_finite_norm(Eigen::Quaterniond(v[7], v[4], v[5], v[6]));  // (w, x, y, z)
    const double norm = p.q.norm();
    if (!(norm > 1e-9))
      throw std::runtime_error(where + "field 'qw': quaternion (qx qy qz qw) has zero norm");
    // Files of other tools round to a few decimals: normalise those. A quaternion that is unit to
    // 1e-12 is kept bit for bit, so our own files round-trip exactly.
    if (std::abs(p.q.norm() - 1.0) > 1e-12) p.q.normalize();
    if (!poses.empty() && p.t < poses.back().t)
      throw std::runtime_error(where + "field 'timestamp': " + tok[0] +
                               " is earlier than the previous pose (timestamps must not decrease)");
    poses.push_back(p);
  }
  return poses;
}

std::vector<Pose> read_tum(const std::string& path) {
  return parse_tum(read_text_file(path), path);
}

std::string format_tum(const std::vector<Pose>& poses) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (const Pose& p : poses) {
    const double v[8] = {p.t, p.p.x(), p.p.y(), p.p.z(), p.q.x(), p.q.y(), p.q.z(), p.q.w()};
    // Every number reads back as the very double written (the time as the fewest decimals that
    // do, the pose with 17 significant digits), so `dynobs perceive` on a recording sees the poses
    // `dynobs run` saw in-process. 9 decimals are not enough: step 35 of 5 ms is at
    // 35 * 0.005 = 0.17500000000000002 s, which "0.175000000" reads back 1 ulp away from.
    out += format_exact(v[0]);
    for (int k = 1; k < 8; ++k) {
      char buf[40];
      std::snprintf(buf, sizeof buf, " %.17g", v[k]);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void write_tum(const std::string& path, const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    if (!std::isfinite(p.t) || !p.p.allFinite() || !p.q.coeffs().allFinite())
      throw std::invalid_argument(path + ": pose " + std::to_string(i) + " is not finite");
  }
  util::write_file_atomic(path, format_tum(poses));
}

}  // namespace dynobs::io
