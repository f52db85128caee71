#include "dynobs/sim/quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dynobs::sim {

namespace {
constexpr double kG = 9.81;

double wrap_angle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return {m(2, 1), m(0, 2), m(1, 0)};
}
}  // namespace

QuadrotorParams QuadrotorParams::from(const DroneSpec& spec) {
  QuadrotorParams p;
  const double k = spec.mass / 1.4;
  const double a = spec.arm / 0.165;
  p.mass = spec.mass;
  p.arm = spec.arm;
  p.inertia *= k * a * a;
  p.max_thrust = 9.0 * k;  // thrust-to-weight about 2.6
  return p;
}

std::array<Eigen::Vector3d, 4> QuadController::rotor_positions(double arm) {
  const double c = arm / std::sqrt(2.0);
  // X layout: front-left, front-right, rear-right, rear-left (x forward, y left).
  return {Eigen::Vector3d(c, c, 0), Eigen::Vector3d(c, -c, 0), Eigen::Vector3d(-c, -c, 0),
          Eigen::Vector3d(-c, c, 0)};
}

std::array<int, 4> QuadController::rotor_spins() {
  return {1, -1, 1, -1};
}

QuadrotorMjcf quadrotor_mjcf(const DroneSpec& spec, const QuadrotorParams& p,
                             const Eigen::Vector3d& start, double yaw) {
  std::ostringstream b, a;
  b.imbue(std::locale::classic());
  a.imbue(std::locale::classic());
  const Eigen::AngleAxisd mount_r(spec.mount_rpy_deg.z() * M_PI / 180, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond mq =
      Eigen::Quaterniond(mount_r) *
      Eigen::AngleAxisd(spec.mount_rpy_deg.y() * M_PI / 180, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(spec.mount_rpy_deg.x() * M_PI / 180, Eigen::Vector3d::UnitX());
  b << "<body name=\"drone\" pos=\"" << start.x() << " " << start.y() << " " << start.z()
    << "\" euler=\"0 0 " << yaw << "\">\n"
    << "  <freejoint name=\"drone_root\"/>\n"
    << "  <inertial pos=\"0 0 0\" mass=\"" << p.mass << "\" diaginertia=\"" << p.inertia.x() << " "
    << p.inertia.y() << " " << p.inertia.z() << "\"/>\n"
    << "  <geom name=\"drone_frame\" type=\"box\" size=\"0.07 0.05 0.025\" rgba=\"0.15 0.15 0.18 "
       "1\" "
       "contype=\"0\" conaffinity=\"0\" mass=\"0\"/>\n";
  const auto rotors = QuadController::rotor_positions(p.arm);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d& r = rotors[i];
    b << "  <geom name=\"drone_arm" << i << "\" type=\"capsule\" fromto=\"0 0 0 " << r.x() << " "
      << r.y()
      << " 0\" size=\"0.008\" rgba=\"0.2 0.2 0.2 1\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>\n"
      << "  <geom name=\"drone_prop" << i << "\" type=\"cylinder\" pos=\"" << r.x() << " " << r.y()
      << " 0.02\" size=\"0.064 0.004\" rgba=\"" << (i < 2 ? "0.9 0.3 0.2" : "0.3 0.3 0.3")
      << " 0.6\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>\n"
      << "  <site name=\"rotor" << i << "\" pos=\"" << r.x() << " " << r.y() << " 0\"/>\n";
  }
  b << "  <site name=\"lidar\" pos=\"" << spec.mount_xyz.x() << " " << spec.mount_xyz.y() << " "
    << spec.mount_xyz.z() << "\" quat=\"" << mq.w() << " " << mq.x() << " " << mq.y() << " "
    << mq.z() << "\" size=\"0.02\"/>\n"
    << "  <geom name=\"drone_lidar\" type=\"box\" pos=\"" << spec.mount_xyz.x() << " "
    << spec.mount_xyz.y() << " " << spec.mount_xyz.z()
    << "\" size=\"0.02 0.035 0.03\" rgba=\"0.1 0.1 0.1 1\" contype=\"0\" "
       "conaffinity=\"0\" mass=\"0\"/>\n"
    << "</body>\n";
  const auto spins = QuadController::rotor_spins();
  for (int i = 0; i < 4; ++i) {
    a << "<general name=\"motor" << i << "\" site=\"rotor" << i << "\" gear=\"0 0 1 0 0 "
      << spins[i] * p.yaw_moment << "\" dyntype=\"filter\" dynprm=\"" << p.motor_tau
      << "\" ctrllimited=\"true\" ctrlrange=\"0 " << p.max_thrust << "\"/>\n";
  }
  return {b.str(), a.str()};
}

FlightPath::FlightPath(const DroneSpec& spec)
    : points_(spec.path), speed_(spec.speed), delay_(spec.start_delay), loop_(spec.loop) {
  if (loop_ && points_.size() > 1) points_.push_back(points_.front());
  s_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    s_.push_back(s_.back() + (points_[i] - points_[i - 1]).norm());
  length_ = s_.back();
}

double FlightPath::initial_yaw() const {
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const Eigen::Vector3d d = points_[i] - points_[0];
    if (d.head<2>().norm() > 1e-6) return std::atan2(d.y(), d.x());
  }
  return 0.0;
}

FlightReference FlightPath::at(double t) const {
  FlightReference r;
  r.position = points_.front();
  r.yaw = initial_yaw();
  if (points_.size() < 2 || length_ <= 0 || speed_ <= 0) return r;
  double s = std::max(0.0, t - delay_) * speed_;
  bool moving = t > delay_;
  if (loop_) {
    s = std::fmod(s, length_);
  } else if (s >= length_) {
    s = length_;
    moving = false;
  }
  std::size_t i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin();
  i = std::clamp<std::size_t>(i, 1, points_.size() - 1);
  const double seg = s_[i] - s_[i - 1];
  const double a = seg > 0 ? (s - s_[i - 1]) / seg : 0.0;
  const Eigen::Vector3d dir =
      seg > 0 ? Eigen::Vector3d((points_[i] - points_[i - 1]) / seg) : Eigen::Vector3d::Zero();
  r.position = points_[i - 1] + a * (points_[i] - points_[i - 1]);
  if (moving) r.velocity = speed_ * dir;
  if (dir.head<2>().norm() > 1e-6) r.yaw = std::atan2(dir.y(), dir.x());
  // While hovering at the end keep the last leg's heading.
  return r;
}

QuadController::QuadController(const QuadrotorParams& params, double initial_yaw)
    : p_(params), yaw_cmd_(initial_yaw) {
  // Mixer: [T, tau_x, tau_y, tau_z] = M f, f the four rotor thrusts.
  Eigen::Matrix4d m;
  const auto rotors = rotor_positions(p_.arm);
  const auto spins = rotor_spins();
  for (int i = 0; i < 4; ++i) {
    m(0, i) = 1.0;
    m(1, i) = rotors[i].y();
    m(2, i) = -rotors[i].x();
    m(3, i) = spins[i] * p_.yaw_moment;
  }
  mix_inv_ = m.inverse();
}

std::array<double, 4> QuadController::update(const QuadState& x, const FlightReference& ref,
                                             double dt) {
  // Outer loops: position -> velocity -> acceleration (with the reference's feed-forward velocity).
  Eigen::Vector3d v_des = ref.velocity + g_.kp_pos * (ref.position - x.position);
  if (v_des.norm() > g_.max_vel) v_des *= g_.max_vel / v_des.norm();
  Eigen::Vector3d acc = g_.kp_vel * (v_des - x.velocity);
  const double h = acc.head<2>().norm();
  if (h > g_.max_acc) acc.head<2>() *= g_.max_acc / h;
  acc.z() = std::clamp(acc.z(), -0.6 * kG, 0.8 * kG);
  // Thrust vector, compensating the linear drag the airframe feels at the current velocity.
  const Eigen::Vector3d force = p_.mass * (acc + Eigen::Vector3d(0, 0, kG)) + p_.drag * x.velocity;

  // Heading: follow the path direction at a bounded yaw rate.
  const double dyaw = wrap_angle(ref.yaw - yaw_cmd_);
  yaw_cmd_ = wrap_angle(yaw_cmd_ + std::clamp(dyaw, -g_.max_yaw_rate * dt, g_.max_yaw_rate * dt));

  // Desired attitude from the thrust direction and heading.
  const Eigen::Vector3d b3 = force.normalized();
  const Eigen::Vector3d c1(std::cos(yaw_cmd_), std::sin(yaw_cmd_), 0);
  const Eigen::Vector3d b2 = b3.cross(c1).normalized();
  Eigen::Matrix3d rd;
  rd.col(0) = b2.cross(b3);
  rd.col(1) = b2;
  rd.col(2) = b3;

  // Geometric attitude control on SO(3).
  const Eigen::Matrix3d& r = x.rotation;
  const Eigen::Vector3d e_r = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
  const Eigen::Vector3d& w = x.angular_velocity;
  const Eigen::Vector3d j = p_.inertia;
  const Eigen::Vector3d kr(j.x() * g_.att_freq * g_.att_freq, j.y() * g_.att_freq * g_.att_freq,
                           j.z() * g_.yaw_freq * g_.yaw_freq);
  const Eigen::Vector3d kw(2 * g_.att_zeta * g_.att_freq * j.x(),
                           2 * g_.att_zeta * g_.att_freq * j.y(),
                           2 * g_.yaw_zeta * g_.yaw_freq * j.z());
  const Eigen::Vector3d jw = j.cwiseProduct(w);
  const Eigen::Vector3d tau = -kr.cwiseProduct(e_r) - kw.cwiseProduct(w) + w.cross(jw);
  const double thrust = force.dot(r.col(2));

  const Eigen::Vector4d f = mix_inv_ * Eigen::Vector4d(thrust, tau.x(), tau.y(), tau.z());
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = std::clamp(f[i], 0.0, p_.max_thrust);
  return out;
}

}  // namespace dynobs::sim
