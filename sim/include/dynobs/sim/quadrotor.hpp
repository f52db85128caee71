// The quadrotor: its MJCF (a free rigid body with four rotor thrust/torque actuators and a LiDAR
// site), the reference along its waypoint path, and a cascaded position -> velocity -> attitude
// controller with a motor mixer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "dynobs/sim/sim_config.hpp"

namespace dynobs::sim {

/// Physical constants of the airframe derived from a DroneSpec.
struct QuadrotorParams {
  double mass = 1.4;
  Eigen::Vector3d inertia{0.0142, 0.0142, 0.0254};  ///< kg m^2, principal
  double arm = 0.165;                               ///< m
  double max_thrust = 9.0;                          ///< N per rotor
  double yaw_moment = 0.016;                        ///< N m of reaction torque per N of thrust
  double motor_tau = 0.02;                          ///< s, first-order rotor lag
  double drag = 0.25;                               ///< N per m/s, linear body drag
  static QuadrotorParams from(const DroneSpec& spec);
};

/// MJCF pieces for the drone: a <body> for <worldbody>, and the <actuator> children.
struct QuadrotorMjcf {
  std::string body;
  std::string actuators;
};
/// Builds the MJCF of a drone named "drone" starting at `start` with yaw `yaw` (rad).
QuadrotorMjcf quadrotor_mjcf(const DroneSpec& spec, const QuadrotorParams& params,
                             const Eigen::Vector3d& start, double yaw);

/// Where the drone should be: a carrot moving along the waypoint polyline at the commanded speed.
struct FlightReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0.0;  ///< face along the path
};

/// The waypoint path as arc length; samples a FlightReference at time t.
class FlightPath {
 public:
  explicit FlightPath(const DroneSpec& spec);
  FlightReference at(double t) const;
  double initial_yaw() const;
  double length() const { return length_; }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> s_;  // arc length at each point
  double length_ = 0.0;
  double speed_, delay_;
  bool loop_;
};

/// The drone's state as the controller sees it (world frame).
struct QuadState {
  Eigen::Vector3d position, velocity;
  Eigen::Matrix3d rotation;          ///< body to world
  Eigen::Vector3d angular_velocity;  ///< body frame
};

/// Cascaded controller: position P -> velocity PI-less P with feed-forward -> thrust vector ->
/// geometric attitude control (Lee et al.) -> mixer to four rotor thrusts.
class QuadController {
 public:
  struct Gains {
    double kp_pos = 1.8;   ///< 1/s: position error to velocity
    double kp_vel = 3.5;   ///< 1/s: velocity error to acceleration
    double max_vel = 4.0;  ///< m/s
    double max_acc = 6.0;  ///< m/s^2 horizontal
    double att_freq = 14.0,
           att_zeta = 0.85;  ///< roll/pitch loop natural frequency (rad/s), damping
    double yaw_freq = 5.0, yaw_zeta = 0.9;
    double max_yaw_rate = 1.2;  ///< rad/s of commanded heading change
  };
  QuadController(const QuadrotorParams& params, double initial_yaw);
  /// Four rotor thrusts (N) for the current state and reference; `dt` advances the yaw command.
  std::array<double, 4> update(const QuadState& state, const FlightReference& ref, double dt);
  /// The rotor positions (body frame) and spin directions used by the mixer and the MJCF.
  static std::array<Eigen::Vector3d, 4> rotor_positions(double arm);
  static std::array<int, 4> rotor_spins();

 private:
  QuadrotorParams p_;
  Gains g_;
  double yaw_cmd_;
  Eigen::Matrix4d mix_inv_;
};

}  // namespace dynobs::sim
