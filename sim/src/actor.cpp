#include "dynobs/sim/actor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dynobs/sim/clearance.hpp"

namespace dynobs::sim {

namespace {

// Proportions of a 1.75 m person (m); everything scales with height / 1.75.
constexpr double kRefHeight = 1.75;
constexpr double kHipZ = 0.93, kShoulderZ = 1.43, kHeadZ = 1.63, kHeadR = 0.11;
constexpr double kHipY = 0.09, kShoulderY = 0.21;
constexpr double kThigh = 0.45, kShin = 0.44, kUpperArm = 0.30, kForearm = 0.27;
constexpr double kThighR = 0.075, kShinR = 0.055, kUpperArmR = 0.045, kForearmR = 0.04;
constexpr double kTorsoHalf[3] = {0.11, 0.18, 0.26};  // depth, width, height half-extents
constexpr double kStrideLength = 1.4;                 // m walked per full gait cycle
constexpr double kHipAmp = 0.45, kKneeAmp = 0.9, kArmAmp = 0.35, kElbow = 0.35;  // rad

Eigen::Quaterniond yaw_quat(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

/// A capsule hanging from `joint` (body frame) swung forward by `pitch` about the body y axis.
BodyPart limb(const std::string& name, const Eigen::Vector3d& joint, double pitch, double length,
              double radius, Eigen::Vector3d* end) {
  const Eigen::Vector3d dir(std::sin(pitch), 0.0, -std::cos(pitch));
  BodyPart p;
  p.name = name;
  p.shape = BodyPart::Shape::Capsule;
  p.size = {radius, 0.5 * length, 0};
  p.pos = joint + 0.5 * length * dir;
  // MuJoCo capsules lie along their local z: rotate z onto dir, a rotation about y by (pi - pitch).
  p.quat = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI - pitch, Eigen::Vector3d::UnitY()));
  if (end) *end = joint + length * dir;
  return p;
}

}  // namespace

std::vector<BodyPart> pedestrian_parts(double height, const RouteState& s, double stride) {
  const double k = height / kRefHeight;
  const double phase = 2.0 * M_PI * s.distance / (kStrideLength * k);
  const double a = std::clamp(stride, 0.0, 1.0);
  std::vector<BodyPart> parts;
  parts.reserve(10);

  BodyPart torso;
  torso.name = "torso";
  torso.shape = BodyPart::Shape::Box;
  torso.size = {kTorsoHalf[0] * k, kTorsoHalf[1] * k, kTorsoHalf[2] * k};
  torso.pos = {0, 0, (kShoulderZ + kHipZ) * 0.5 * k + 0.01 * k};
  parts.push_back(torso);

  BodyPart head;
  head.name = "head";
  head.shape = BodyPart::Shape::Sphere;
  head.size = {kHeadR * k, 0, 0};
  head.pos = {0, 0, kHeadZ * k};
  parts.push_back(head);

  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;  // left (+y) then right
    const double swing = (side == 0 ? 1.0 : -1.0) * std::sin(phase);
    const double hip = kHipAmp * a * swing;
    // The knee bends while the leg swings forward (the hip angle is rising).
    const double rising = (side == 0 ? 1.0 : -1.0) * std::cos(phase);
    const double knee = kKneeAmp * a * std::max(0.0, rising) * 0.8 + 0.05 * a;
    Eigen::Vector3d knee_pos, elbow_pos;
    const std::string sname = side == 0 ? "_l" : "_r";
    parts.push_back(limb("thigh" + sname, {0, sy * kHipY * k, kHipZ * k}, hip, kThigh * k,
                         kThighR * k, &knee_pos));
    parts.push_back(limb("shin" + sname, knee_pos, hip - knee, kShin * k, kShinR * k, nullptr));
    const double shoulder = -kArmAmp * a * swing;  // arms swing against the legs
    parts.push_back(limb("upperarm" + sname, {0, sy * kShoulderY * k, kShoulderZ * k}, shoulder,
                         kUpperArm * k, kUpperArmR * k, &elbow_pos));
    parts.push_back(limb("forearm" + sname, elbow_pos, shoulder + kElbow * (0.5 + 0.5 * a),
                         kForearm * k, kForearmR * k, nullptr));
  }

  // Lift the body so the lowest point of the legs touches the ground, then place it in the world.
  double lowest = 1e9;
  for (const auto& p : parts) {
    if (p.shape != BodyPart::Shape::Capsule) continue;
    const Eigen::Vector3d axis = p.quat * Eigen::Vector3d::UnitZ();
    lowest = std::min(lowest, p.pos.z() - std::fabs(axis.z()) * p.size.y() - p.size.x());
  }
  const Eigen::Quaterniond yaw = yaw_quat(s.heading);
  const Eigen::Vector3d base(s.position.x(), s.position.y(), -lowest);
  for (auto& p : parts) {
    p.pos = yaw * p.pos + base;
    p.quat = (yaw * p.quat).normalized();
  }
  return parts;
}

namespace {
/// The actor's route; a motion it cannot build is an error naming the actor.
Route actor_route(const ActorSpec& spec, double duration, std::uint64_t seed,
                  const std::vector<Footprint>& obstacles,
                  const std::vector<MovingObstacle>& movers) {
  try {
    return build_route(spec.motion, duration, seed, obstacles, movers, ground_radius(spec));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("actor " + std::to_string(spec.id) + ": motion: " + e.what());
  }
}
}  // namespace

Actor::Actor(const ActorSpec& spec, double duration, std::uint64_t seed,
             const std::vector<Footprint>& obstacles, const std::vector<MovingObstacle>& movers)
    : spec_(spec), route_(actor_route(spec, duration, seed, obstacles, movers)) {}

double Actor::stride_amount(double t) const {
  // Mean speed over the last 0.4 s, relative to a normal walking pace: the gait fades in and out
  // smoothly when the walker starts or stops instead of snapping.
  constexpr double kWindow = 0.4, kPace = 1.1;
  const double d1 = route_.at(t).distance;
  const double d0 = route_.at(t - kWindow).distance;
  return std::clamp((d1 - d0) / kWindow / kPace, 0.0, 1.0);
}

std::vector<BodyPart> Actor::parts(double t) const {
  RouteState s = route_.at(t);
  if (!spec_.face_motion) s.heading = spec_.motion.yaw;
  if (spec_.kind == "pedestrian") return pedestrian_parts(spec_.height, s, stride_amount(t));
  BodyPart box;
  box.name = "box";
  box.shape = BodyPart::Shape::Box;
  box.size = 0.5 * spec_.size;
  box.pos = {s.position.x(), s.position.y(), spec_.elevation + 0.5 * spec_.size.z()};
  box.quat = yaw_quat(s.heading);
  return {box};
}

GtObject Actor::ground_truth(double t, double moving_threshold) const {
  GtObject g;
  g.id = spec_.id;
  g.cls = spec_.kind;
  const RouteState s = route_.at(t);
  g.velocity = {s.velocity.x(), s.velocity.y(), 0.0};
  g.moving = g.velocity.norm() > moving_threshold;
  const double heading = spec_.face_motion ? s.heading : spec_.motion.yaw;
  g.q = yaw_quat(heading);
  // The true oriented box: the extents of every part in the actor's heading frame.
  const Eigen::Matrix3d rt = g.q.toRotationMatrix().transpose();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& p : parts(t)) {
    const Eigen::Matrix3d r = rt * p.quat.toRotationMatrix();
    const Eigen::Vector3d c = rt * p.pos;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (p.shape) {
      case BodyPart::Shape::Box:
        half = r.cwiseAbs() * p.size;
        break;
      case BodyPart::Shape::Sphere:
        half = Eigen::Vector3d::Constant(p.size.x());
        break;
      case BodyPart::Shape::Capsule:
        half = r.col(2).cwiseAbs() * p.size.y() + Eigen::Vector3d::Constant(p.size.x());
        break;
    }
    lo = lo.cwiseMin(c - half);
    hi = hi.cwiseMax(c + half);
  }
  g.size = hi - lo;
  g.center = g.q * (0.5 * (lo + hi));
  return g;
}

}  // namespace dynobs::sim
