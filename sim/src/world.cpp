#include "dynobs/sim/world.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "dynobs/sim/clearance.hpp"
#include "dynobs/util/file.hpp"

namespace dynobs::sim {

namespace {

const char* shape_name(BodyPart::Shape s) {
  switch (s) {
    case BodyPart::Shape::Box:
      return "box";
    case BodyPart::Shape::Sphere:
      return "sphere";
    case BodyPart::Shape::Capsule:
      return "capsule";
  }
  return "box";
}

std::string part_body_name(int actor_id, const std::string& part) {
  return "actor" + std::to_string(actor_id) + "_" + part;
}

/// Throws std::invalid_argument for the first actor whose route goes into a fixed geom.
void check_clearance(const SimConfig& config, const std::vector<Actor>& actors,
                     const std::vector<StaticObstacle>& fixed) {
  for (std::size_t i = 0; i < actors.size(); ++i) {
    const auto clash = first_clash(actors[i], fixed, config.duration);
    if (!clash) continue;
    const ActorSpec& a = actors[i].spec();
    char where[160];
    std::snprintf(where, sizeof where,
                  "at t = %.2f s, centred at (%.2f, %.2f), it is %.2f m inside", clash->t,
                  clash->position.x(), clash->position.y(), clash->depth);
    throw std::invalid_argument(
        (config.name.empty() ? std::string() : config.name + ": ") + "actors[" + std::to_string(i) +
        "] (id " + std::to_string(a.id) + ", " + a.kind + "): " + where + " the fixed geom '" +
        clash->geom + "' of " + config.scene +
        ": expected a route clear of the scene's obstacles (actors are moved kinematically, so "
        "nothing else stops them)");
  }
  // Two routes given as they are must not run through each other (random walks keep clear).
  for (std::size_t i = 0; i < actors.size(); ++i) {
    for (std::size_t j = i + 1; j < actors.size(); ++j) {
      const ActorSpec& a = actors[i].spec();
      const ActorSpec& b = actors[j].spec();
      if (a.motion.type == MotionSpec::Type::RandomWalk ||
          b.motion.type == MotionSpec::Type::RandomWalk)
        continue;
      const auto clash = first_clash(actors[i], actors[j], config.duration);
      if (!clash) continue;
      char where[160];
      std::snprintf(where, sizeof where,
                    "at t = %.2f s, with actors[%zu] centred at (%.2f, %.2f), they overlap by "
                    "%.2f m",
                    clash->t, i, clash->position.x(), clash->position.y(), clash->depth);
      throw std::invalid_argument(
          (config.name.empty() ? std::string() : config.name + ": ") + "actors[" +
          std::to_string(i) + "] (id " + std::to_string(a.id) + ", " + a.kind + ") and actors[" +
          std::to_string(j) + "] (id " + std::to_string(b.id) + ", " + b.kind + "): " + where +
          ": expected routes that keep the two apart (actors are moved kinematically, so nothing "
          "else stops them)");
    }
  }
}

}  // namespace

std::string world_mjcf(const SimConfig& sc, const std::vector<Actor>& actors) {
  std::string xml = util::read_file(sc.scene);
  const auto wb_end = xml.rfind("</worldbody>");
  const auto mj_end = xml.rfind("</mujoco>");
  if (wb_end == std::string::npos || mj_end == std::string::npos)
    throw std::runtime_error(sc.scene +
                             ": not an MJCF scene (expected <mujoco> with a <worldbody>)");
  if (xml.find("<option") != std::string::npos)
    throw std::runtime_error(sc.scene +
                             ": scene files must not set <option>: the scenario sets the timestep");

  std::ostringstream bodies, acts;
  bodies.imbue(std::locale::classic());
  for (const auto& actor : actors) {
    const auto& rgb = actor.spec().rgb;
    for (const auto& p : actor.parts(0.0)) {
      const std::string name = part_body_name(actor.spec().id, p.name);
      bodies << "<body name=\"" << name << "\" mocap=\"true\" pos=\"" << p.pos.x() << " "
             << p.pos.y() << " " << p.pos.z() << "\">\n  <geom name=\"" << name << "\" type=\""
             << shape_name(p.shape) << "\" size=\"" << p.size.x() << " " << p.size.y() << " "
             << p.size.z() << "\" rgba=\"" << rgb.x() << " " << rgb.y() << " " << rgb.z()
             << " 1\" contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n</body>\n";
    }
  }
  const FlightPath path(sc.drone);
  const QuadrotorParams params = QuadrotorParams::from(sc.drone);
  const QuadrotorMjcf drone =
      quadrotor_mjcf(sc.drone, params, path.at(0).position, path.initial_yaw());
  bodies << drone.body;
  acts << "<actuator>\n" << drone.actuators << "</actuator>\n";

  std::ostringstream head;
  head.imbue(std::locale::classic());
  head.precision(17);
  head << "<option timestep=\"" << sc.timestep << "\"/>\n";
  if (xml.find("<compiler") == std::string::npos) {
    const std::string dir = std::filesystem::path(sc.scene).parent_path().string();
    head << "<compiler meshdir=\"" << dir << "\" texturedir=\"" << dir << "\"/>\n";
  }
  std::string out = xml.substr(0, wb_end) + bodies.str() + xml.substr(wb_end, mj_end - wb_end) +
                    acts.str() + xml.substr(mj_end);
  const auto open = out.find('>', out.find("<mujoco"));
  out.insert(open + 1, "\n" + head.str());
  return out;
}

std::vector<Footprint> static_footprints(const mjModel* m) {
  std::vector<Footprint> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;  // only the world body's geoms are fixed
    const int type = m->geom_type[g];
    const mjtNum* pos = m->geom_pos + 3 * g;
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* q = m->geom_quat + 4 * g;
    Footprint f;
    f.center = {pos[0], pos[1]};
    double half_height = 0.0;
    if (type == mjGEOM_BOX) {
      f.half = {size[0], size[1]};
      f.yaw =
          std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
      half_height = size[2];
    } else if (!round_extent(type, size, f, half_height)) {
      continue;  // planes are the ground; meshes and height fields are not walked round
    }
    // Only what stands in a walker's way: between ankle and head height.
    if (pos[2] - half_height < 1.8 && pos[2] + half_height > 0.1) out.push_back(f);
  }
  return out;
}

mjModel* load_mjcf_string(const std::string& xml, const std::string& name) {
  // The MJCF parser of MuJoCo 2.2 is not documented as reentrant: sweeps load worlds on several
  // threads, so loading is serialised (stepping and ray casting are not).
  static std::mutex load_mutex;
  std::lock_guard<std::mutex> lock(load_mutex);
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const std::string file = "dynobs_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0)
    throw std::runtime_error(name + ": cannot create MuJoCo VFS file");
  const int idx = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(name + ": MuJoCo could not load the world: " + error);
  return m;
}

World::World(const SimConfig& config) : config_(config), path_(config.drone) {
  // Each actor draws its random walk from its own stream: adding an actor leaves the others alone.
  auto actor_seed = [&](std::size_t i) {
    return config.seed * 1000003ULL + static_cast<std::uint64_t>(config.actors[i].id);
  };
  for (std::size_t i = 0; i < config.actors.size(); ++i)
    actors_.emplace_back(config.actors[i], config.duration + 1.0, actor_seed(i));
  model_ = load_mjcf_string(world_mjcf(config_, actors_), config.scene);
  // Random walks go round the scene's static obstacles, which are known only now; the actors'
  // bodies do not depend on their routes, so the routes are simply drawn again.
  // They also keep out of each other's way: the routes given as they are first, then each random
  // walk, in the scenario's order, round every route built before it.
  try {
    const std::vector<Footprint> obstacles = static_footprints(model_);
    std::vector<std::size_t> order;
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < config.actors.size(); ++i)
        if ((config.actors[i].motion.type == MotionSpec::Type::RandomWalk) == (pass == 1))
          order.push_back(i);
    std::vector<MovingObstacle> movers;
    for (std::size_t i : order) {
      actors_[i] = Actor(config.actors[i], config.duration + 1.0, actor_seed(i), obstacles, movers);
      movers.push_back(MovingObstacle{&actors_[i].route(), ground_radius(config.actors[i])});
    }
    check_clearance(config, actors_, static_obstacles(model_));
  } catch (...) {
    mj_deleteModel(model_);  // the destructor does not run for a constructor that throws
    model_ = nullptr;
    throw;
  }
  data_ = mj_makeData(model_);
  params_ = QuadrotorParams::from(config.drone);
  controller_ = std::make_unique<QuadController>(params_, path_.initial_yaw());

  drone_body_ = mj_name2id(model_, mjOBJ_BODY, "drone");
  lidar_site_ = mj_name2id(model_, mjOBJ_SITE, "lidar");
  const int joint = mj_name2id(model_, mjOBJ_JOINT, "drone_root");
  drone_qpos_ = model_->jnt_qposadr[joint];
  drone_qvel_ = model_->jnt_dofadr[joint];
  for (int i = 0; i < 4; ++i)
    motor_[i] = mj_name2id(model_, mjOBJ_ACTUATOR, ("motor" + std::to_string(i)).c_str());

  for (const auto& actor : actors_) {
    std::vector<int> ids;
    for (const auto& p : actor.parts(0.0)) {
      const int b = mj_name2id(model_, mjOBJ_BODY, part_body_name(actor.spec().id, p.name).c_str());
      ids.push_back(model_->body_mocapid[b]);
    }
    actor_mocap_.push_back(std::move(ids));
  }

  geom_labels_.assign(model_->ngeom, kGtStatic);
  for (int g = 0; g < model_->ngeom; ++g) {
    const char* gname = mj_id2name(model_, mjOBJ_GEOM, g);
    const std::string n = gname ? gname : "";
    if (model_->geom_type[g] == mjGEOM_PLANE || n.rfind("ground", 0) == 0 ||
        n.rfind("floor", 0) == 0)
      geom_labels_[g] = kGtGround;
    const char* bname = mj_id2name(model_, mjOBJ_BODY, model_->geom_bodyid[g]);
    const std::string b = bname ? bname : "";
    for (const auto& actor : actors_)
      if (b.rfind("actor" + std::to_string(actor.spec().id) + "_", 0) == 0)
        geom_labels_[g] = actor.spec().id;
  }

  // Start hovering: rotors at hover thrust, actors at t = 0, kinematics consistent.
  for (int i = 0; i < 4; ++i) {
    data_->ctrl[motor_[i]] = params_.mass * 9.81 / 4.0;
    // MuJoCo 2.2 keeps the activations of actuators with dynamics at the end, in actuator order.
    const int act = motor_[i] - (model_->nu - model_->na);
    if (act >= 0) data_->act[act] = data_->ctrl[motor_[i]];
  }
  place_actors(0.0);
  mj_forward(model_, data_);
}

World::~World() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void World::place_actors(double t) {
  for (std::size_t a = 0; a < actors_.size(); ++a) {
    const auto parts = actors_[a].parts(t);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const int id = actor_mocap_[a][k];
      for (int j = 0; j < 3; ++j) data_->mocap_pos[3 * id + j] = parts[k].pos[j];
      data_->mocap_quat[4 * id + 0] = parts[k].quat.w();
      data_->mocap_quat[4 * id + 1] = parts[k].quat.x();
      data_->mocap_quat[4 * id + 2] = parts[k].quat.y();
      data_->mocap_quat[4 * id + 3] = parts[k].quat.z();
    }
  }
}

QuadState World::drone_state() const {
  QuadState s;
  const mjtNum* q = data_->qpos + drone_qpos_;
  const mjtNum* v = data_->qvel + drone_qvel_;
  s.position = {q[0], q[1], q[2]};
  s.rotation = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  s.velocity = {v[0], v[1], v[2]};          // free joint: world-frame linear velocity
  s.angular_velocity = {v[3], v[4], v[5]};  // free joint: body-frame angular velocity
  return s;
}

void World::step() {
  const double dt = model_->opt.timestep;
  const QuadState s = drone_state();
  const auto thrust = controller_->update(s, path_.at(data_->time), dt);
  for (int i = 0; i < 4; ++i) data_->ctrl[motor_[i]] = thrust[i];
  // Linear aerodynamic drag on the airframe.
  for (int j = 0; j < 3; ++j)
    data_->xfrc_applied[6 * drone_body_ + j] = -params_.drag * s.velocity[j];
  mj_step(model_, data_);
  // The clock is the step count times the step, not MuJoCo's running sum (which drifts by up to
  // 6e-6 s over 10 h at 2 ms steps, and put a 1109 s frame's last point past its last pose).
  ++steps_;
  data_->time = static_cast<double>(steps_) * dt;
  // mj_step leaves the kinematics at the start of the step: recompute them at the new time with
  // the actors placed there, so poses read after step() all belong to time().
  place_actors(data_->time);
  mj_kinematics(model_, data_);
}

Pose World::sensor_pose() const {
  Pose p;
  p.t = data_->time;
  const mjtNum* x = data_->site_xpos + 3 * lidar_site_;
  const mjtNum* r = data_->site_xmat + 9 * lidar_site_;
  Eigen::Matrix3d rot;
  rot << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];  // row-major
  p.q = Eigen::Quaterniond(rot).normalized();
  p.p = {x[0], x[1], x[2]};
  return p;
}

std::vector<GtObject> World::ground_truth() const {
  std::vector<GtObject> out;
  for (const auto& a : actors_)
    out.push_back(a.ground_truth(data_->time, config_.moving_threshold));
  return out;
}

}  // namespace dynobs::sim
