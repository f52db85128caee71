#include "dynobs/sim/raycaster.hpp"

#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace dynobs::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Below this many 16-ray packets cast() stays on the calling thread (TBB overhead dominates).
constexpr int kMinParallelPackets = 32;

/// An analytic geom in the frame of the Embree scene holding it (MuJoCo's size convention).
struct Shape {
  int type = mjGEOM_SPHERE;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // plane: half-sizes, 0 replaced by the extent
};

/// Calls take(t) for both real roots of a t² + 2 b t + c = 0.
template <class F>
void quadratic_roots(double a, double b, double c, F&& take) {
  if (!(a > 0.0)) return;
  const double det = b * b - a * c;
  if (det < 0.0) return;
  const double sq = std::sqrt(det);
  take((-b - sq) / a);
  take((-b + sq) / a);
}

/// Smallest t in [lo, hi] where o + t d meets the surface of `s`, or +inf.
double intersect_shape(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                       double lo, double hi) {
  const Eigen::Vector3d p = s.rot.transpose() * (o - s.pos);
  const Eigen::Vector3d v = s.rot.transpose() * d;
  double best = kInf;
  auto take = [&](double t) {
    if (t >= lo && t <= hi && t < best) best = t;
  };
  const double r = s.size.x(), h = s.size.y();
  switch (s.type) {
    case mjGEOM_PLANE: {  // one-sided like mj_ray: only rays travelling towards -z hit
      if (v.z() < 0.0) {
        const double t = -p.z() / v.z();
        const Eigen::Vector3d x = p + t * v;
        if (std::abs(x.x()) <= s.size.x() && std::abs(x.y()) <= s.size.y()) take(t);
      }
      break;
    }
    case mjGEOM_SPHERE:
      quadratic_roots(v.dot(v), v.dot(p), p.dot(p) - r * r, take);
      break;
    case mjGEOM_ELLIPSOID: {
      const Eigen::Vector3d q = p.cwiseQuotient(s.size), w = v.cwiseQuotient(s.size);
      quadratic_roots(w.dot(w), w.dot(q), q.dot(q) - 1.0, take);
      break;
    }
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: {
      // round side, between the flat ends z = ±h (skipped for rays parallel to the axis)
      const double a = v.x() * v.x() + v.y() * v.y();
      const double b = v.x() * p.x() + v.y() * p.y();
      const double c = p.x() * p.x() + p.y() * p.y() - r * r;
      quadratic_roots(a, b, c, [&](double t) {
        if (std::abs(p.z() + t * v.z()) <= h) take(t);
      });
      for (double side : {-1.0, 1.0}) {
        if (s.type == mjGEOM_CAPSULE) {  // hemisphere beyond the end z = side·h
          const Eigen::Vector3d q = p - Eigen::Vector3d(0.0, 0.0, side * h);
          quadratic_roots(v.dot(v), v.dot(q), q.dot(q) - r * r, [&](double t) {
            if (side * (p.z() + t * v.z()) >= h) take(t);
          });
        } else if (v.z() != 0.0) {  // flat disk z = side·h
          const double t = (side * h - p.z()) / v.z();
          const double x = p.x() + t * v.x(), y = p.y() + t * v.y();
          if (x * x + y * y <= r * r) take(t);
        }
      }
      break;
    }
    default:
      break;
  }
  return best;
}

/// Axis-aligned half-extents of `s` about its centre.
Eigen::Vector3d shape_half_extent(const Shape& s) {
  const Eigen::Matrix3d& R = s.rot;
  const double r = s.size.x(), h = s.size.y();
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i) {
    switch (s.type) {
      case mjGEOM_PLANE:
        e[i] = std::abs(R(i, 0)) * s.size.x() + std::abs(R(i, 1)) * s.size.y();
        break;
      case mjGEOM_SPHERE:
        e[i] = r;
        break;
      case mjGEOM_ELLIPSOID:
        e[i] = R.row(i).cwiseProduct(s.size.transpose()).norm();
        break;
      case mjGEOM_CAPSULE:
        e[i] = std::abs(R(i, 2)) * h + r;
        break;
      default:  // cylinder
        e[i] = std::abs(R(i, 2)) * h + r * std::sqrt(std::max(0.0, 1.0 - R(i, 2) * R(i, 2)));
        break;
    }
  }
  return e;
}

void shape_bounds(const RTCBoundsFunctionArguments* args) {
  const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
  const Eigen::Vector3d e = shape_half_extent(s);
  const double pad = 1e-5 * (1.0 + e.maxCoeff() + s.pos.cwiseAbs().maxCoeff());
  const Eigen::Vector3d lo = s.pos - e - Eigen::Vector3d::Constant(pad);
  const Eigen::Vector3d hi = s.pos + e + Eigen::Vector3d::Constant(pad);
  RTCBounds* b = args->bounds_o;
  b->lower_x = static_cast<float>(lo.x());
  b->lower_y = static_cast<float>(lo.y());
  b->lower_z = static_cast<float>(lo.z());
  b->upper_x = static_cast<float>(hi.x());
  b->upper_y = static_cast<float>(hi.y());
  b->upper_z = static_cast<float>(hi.z());
}

/// Origin and direction of ray i of an Embree ray packet of size N.
inline void ray_of(RTCRayN* ray, unsigned N, unsigned i, Eigen::Vector3d& o, Eigen::Vector3d& d) {
  o = {RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i)};
  d = {RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i)};
}

void shape_intersect(const RTCIntersectFunctionNArguments* args) {
  const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
  const unsigned N = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    Eigen::Vector3d o, d;
    ray_of(ray, N, i, o, d);
    const double t = intersect_shape(s, o, d, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i));
    if (!(t < kInf)) continue;
    RTCRayN_tfar(ray, N, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, N, i) = 0.0f;
    RTCHitN_Ng_y(hit, N, i) = 0.0f;
    RTCHitN_Ng_z(hit, N, i) = 1.0f;
    RTCHitN_u(hit, N, i) = 0.0f;
    RTCHitN_v(hit, N, i) = 0.0f;
    RTCHitN_primID(hit, N, i) = args->primID;
    RTCHitN_geomID(hit, N, i) = args->geomID;
    RTCHitN_instID(hit, N, i, 0) = args->context->instID[0];
  }
}

void shape_occluded(const RTCOccludedFunctionNArguments* args) {
  const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
  const unsigned N = args->N;
  RTCRayN* ray = args->ray;
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    Eigen::Vector3d o, d;
    ray_of(ray, N, i, o, d);
    if (intersect_shape(s, o, d, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i)) < kInf)
      RTCRayN_tfar(ray, N, i) = -std::numeric_limits<float>::infinity();
  }
}

/// One Embree device for the process (creating one costs about a millisecond, more than a small
/// scene), retained for the caller: every RayCaster releases its reference.
RTCDevice shared_device() {
  static const RTCDevice device = rtcNewDevice(nullptr);
  if (device) rtcRetainDevice(device);
  return device;
}

using Transform = std::array<float, 12>;  // 3x4 row-major

/// Static scene (body 0) or one moving rigid group rooted at `body`.
struct Group {
  int body = 0;
  RTCScene scene = nullptr;
  RTCGeometry instance = nullptr;  // null if the group has no mirrored geom
  std::vector<int> geom_of;        // Embree geomID -> MuJoCo geom id
  Transform last{};                // the pose given last (moving groups)
};

Transform to_transform(const double* xpos, const double* xmat) {
  Transform xfm;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) xfm[4 * r + c] = static_cast<float>(xmat[3 * r + c]);
    xfm[4 * r + 3] = static_cast<float>(xpos[r]);
  }
  return xfm;
}

void set_transform(RTCGeometry instance, int step, const Transform& xfm) {
  rtcSetGeometryTransform(instance, static_cast<unsigned>(step), RTC_FORMAT_FLOAT3X4_ROW_MAJOR,
                          xfm.data());
}

}  // namespace

struct RayCaster::Impl {
  RayCasterConfig config;
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<Group> groups;       // groups[0]: static geometry
  std::vector<int> group_of_inst;  // Embree instance id in `top` -> group index
  std::deque<Shape> shapes;        // user-geometry payloads (stable addresses)
  std::vector<int> geom_group;     // MuJoCo geom -> group index (-1: skipped)
  std::vector<unsigned> geom_rtc;  // MuJoCo geom -> Embree geomID in its group
  std::vector<int> geom_body, body_parent;
  std::vector<int> skipped;
  int steps = 1;  // motion time steps of every moving instance
  mutable std::mutex arena_mutex;
  mutable std::map<int, std::unique_ptr<tbb::task_arena>> arenas;  // by thread count

  /// The arena of `threads` workers, created on first use and kept (creating one per call costs
  /// more than casting a physics step's few hundred rays).
  tbb::task_arena& arena(int threads) const {
    std::lock_guard<std::mutex> lock(arena_mutex);
    auto& a = arenas[threads];
    if (!a) a = std::make_unique<tbb::task_arena>(threads);
    return *a;
  }

  ~Impl() {
    for (auto& g : groups)
      if (g.scene) rtcReleaseScene(g.scene);
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) const {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
      throw std::runtime_error(std::string("RayCaster: Embree error ") + std::to_string(e) +
                               " while " + what);
  }

  void add_triangles(Group& g, const std::vector<Eigen::Vector3f>& v,
                     const std::vector<Eigen::Vector3i>& f, int geom) {
    RTCGeometry rg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        rg, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        rg, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), f.size()));
    if (!vb || !ib) check("allocating triangle buffers");
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int c = 0; c < 3; ++c) vb[3 * i + c] = v[i][c];
    for (std::size_t i = 0; i < f.size(); ++i)
      for (int c = 0; c < 3; ++c) ib[3 * i + c] = static_cast<unsigned>(f[i][c]);
    attach(g, rg, geom);
  }

  void add_shape(Group& g, const Shape& s, int geom) {
    shapes.push_back(s);
    RTCGeometry rg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(rg, 1);
    rtcSetGeometryUserData(rg, &shapes.back());
    rtcSetGeometryBoundsFunction(rg, shape_bounds, nullptr);
    rtcSetGeometryIntersectFunction(rg, shape_intersect);
    rtcSetGeometryOccludedFunction(rg, shape_occluded);
    attach(g, rg, geom);
  }

  void attach(Group& g, RTCGeometry rg, int geom) {
    rtcCommitGeometry(rg);
    const unsigned id = rtcAttachGeometry(g.scene, rg);
    rtcReleaseGeometry(rg);
    if (g.geom_of.size() <= id) g.geom_of.resize(id + 1, -1);
    g.geom_of[id] = geom;
    geom_rtc[static_cast<std::size_t>(geom)] = id;
  }
};

RayCaster::RayCaster(const mjModel* m, const RayCasterConfig& config)
    : impl_(std::make_unique<Impl>()) {
  if (!m) throw std::invalid_argument("RayCaster: null mjModel");
  if (config.threads < 1) throw std::invalid_argument("RayCaster: threads must be >= 1");
  if (!(config.plane_extent > 0.0))
    throw std::invalid_argument("RayCaster: plane_extent must be > 0");
  Impl& I = *impl_;
  I.config = config;
  I.device = shared_device();
  if (!I.device) throw std::runtime_error("RayCaster: cannot create the Embree device");

  // Rigid groups: a body with joints (weldid) or a mocap body roots one; the rest inherit.
  std::vector<int> root(static_cast<std::size_t>(m->nbody), 0);
  I.body_parent.assign(m->body_parentid, m->body_parentid + m->nbody);
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] != 0)
      root[b] = m->body_weldid[b];
    else if (m->body_mocapid[b] >= 0)
      root[b] = b;
    else
      root[b] = root[m->body_parentid[b]];
  }
  std::vector<int> group_of_body(static_cast<std::size_t>(m->nbody), -1);
  I.groups.emplace_back();
  group_of_body[0] = 0;
  for (int b = 1; b < m->nbody; ++b) {
    if (root[b] == b) {
      group_of_body[b] = static_cast<int>(I.groups.size());
      I.groups.emplace_back();
      I.groups.back().body = b;
    }
  }
  for (auto& g : I.groups) {
    g.scene = rtcNewScene(I.device);
    rtcSetSceneFlags(g.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(g.scene, RTC_BUILD_QUALITY_HIGH);  // built once: best traversal
  }

  // Geometry, in the frame of each group's root body at the model's reference configuration.
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  mjData* d = data.get();
  if (!d) throw std::runtime_error("RayCaster: mj_makeData failed");
  mj_kinematics(m, d);
  I.geom_group.assign(static_cast<std::size_t>(m->ngeom), -1);
  I.geom_rtc.assign(static_cast<std::size_t>(m->ngeom), 0);
  I.geom_body.assign(m->geom_bodyid, m->geom_bodyid + m->ngeom);
  for (int i = 0; i < m->ngeom; ++i) {
    const int type = m->geom_type[i];
    const int mat = m->geom_matid[i];
    const float alpha = mat >= 0 ? m->mat_rgba[4 * mat + 3] : m->geom_rgba[4 * i + 3];
    if (alpha == 0.0f || type == mjGEOM_HFIELD || (type == mjGEOM_MESH && m->geom_dataid[i] < 0) ||
        type > mjGEOM_MESH) {
      I.skipped.push_back(i);
      continue;
    }
    const int gi = group_of_body[root[m->geom_bodyid[i]]];
    Group& g = I.groups[gi];
    const Eigen::Map<const Eigen::Vector3d> xg(d->geom_xpos + 3 * i);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rg(d->geom_xmat + 9 * i);
    Eigen::Vector3d pos = xg;
    Eigen::Matrix3d R = Rg;
    if (g.body != 0) {
      const Eigen::Map<const Eigen::Vector3d> xb(d->xpos + 3 * g.body);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rb(d->xmat + 9 * g.body);
      pos = Rb.transpose() * (xg - xb);
      R = Rb.transpose() * Rg;
    }
    const Eigen::Vector3d size(m->geom_size[3 * i], m->geom_size[3 * i + 1],
                               m->geom_size[3 * i + 2]);
    I.geom_group[i] = gi;
    if (type == mjGEOM_BOX) {
      std::vector<Eigen::Vector3f> v(8);
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1 ? 1 : -1) * size.x(), (c & 2 ? 1 : -1) * size.y(),
                                     (c & 4 ? 1 : -1) * size.z());
        v[c] = (pos + R * corner).cast<float>();
      }
      const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                               {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
      std::vector<Eigen::Vector3i> f;
      for (const auto& q : quads) {
        f.emplace_back(q[0], q[1], q[2]);
        f.emplace_back(q[0], q[2], q[3]);
      }
      I.add_triangles(g, v, f, i);
    } else if (type == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[i];
      const int va = m->mesh_vertadr[mesh], nv = m->mesh_vertnum[mesh];
      const int fa = m->mesh_faceadr[mesh], nf = m->mesh_facenum[mesh];
      std::vector<Eigen::Vector3f> v(static_cast<std::size_t>(nv));
      for (int k = 0; k < nv; ++k) {
        const float* p = m->mesh_vert + 3 * (va + k);
        v[k] = (pos + R * Eigen::Vector3d(p[0], p[1], p[2])).cast<float>();
      }
      std::vector<Eigen::Vector3i> f(static_cast<std::size_t>(nf));
      for (int k = 0; k < nf; ++k) {
        const int* q = m->mesh_face + 3 * (fa + k);
        for (int c = 0; c < 3; ++c) {
          if (q[c] < 0 || q[c] >= nv) {
            throw std::runtime_error("RayCaster: mesh " + std::to_string(mesh) +
                                     " has a face index out of range");
          }
        }
        f[k] = Eigen::Vector3i(q[0], q[1], q[2]);
      }
      I.add_triangles(g, v, f, i);
    } else {
      Shape s;
      s.type = type;
      s.pos = pos;
      s.rot = R;
      s.size = size;
      if (type == mjGEOM_PLANE) {
        if (!(s.size.x() > 0.0)) s.size.x() = config.plane_extent;
        if (!(s.size.y() > 0.0)) s.size.y() = config.plane_extent;
      }
      I.add_shape(g, s, i);
    }
  }

  I.top = rtcNewScene(I.device);
  rtcSetSceneFlags(I.top, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(I.top, RTC_BUILD_QUALITY_MEDIUM);
  for (std::size_t gi = 0; gi < I.groups.size(); ++gi) {
    Group& g = I.groups[gi];
    rtcCommitScene(g.scene);
    if (g.geom_of.empty()) continue;
    g.instance = rtcNewGeometry(I.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g.instance, g.scene);
    g.last = to_transform(d->xpos + 3 * g.body, d->xmat + 9 * g.body);
    set_transform(g.instance, 0, g.last);
    rtcCommitGeometry(g.instance);
    const unsigned id = rtcAttachGeometry(I.top, g.instance);
    rtcReleaseGeometry(g.instance);  // the scene keeps it alive
    if (I.group_of_inst.size() <= id) I.group_of_inst.resize(id + 1, -1);
    I.group_of_inst[id] = static_cast<int>(gi);
  }
  rtcCommitScene(I.top);
  I.check("building the scene");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

void RayCaster::update(const mjData* d) {
  if (!d) throw std::invalid_argument("RayCaster::update: null mjData");
  Impl& I = *impl_;
  for (int step = 0; step < I.steps; ++step) record(d, step);
  commit();
}

void RayCaster::set_time_steps(int steps) {
  if (steps < 1) throw std::invalid_argument("RayCaster::set_time_steps: steps must be >= 1");
  Impl& I = *impl_;
  I.steps = steps;
  for (std::size_t gi = 1; gi < I.groups.size(); ++gi) {
    Group& g = I.groups[gi];
    if (!g.instance) continue;
    rtcSetGeometryTimeStepCount(g.instance, static_cast<unsigned>(steps));
    for (int step = 0; step < steps; ++step) set_transform(g.instance, step, g.last);
  }
  commit();
  I.check("setting motion time steps");
}

int RayCaster::time_steps() const {
  return impl_->steps;
}

void RayCaster::record(const mjData* d, int step) {
  if (!d) throw std::invalid_argument("RayCaster::record: null mjData");
  Impl& I = *impl_;
  if (step < 0 || step >= I.steps)
    throw std::out_of_range("RayCaster::record: step " + std::to_string(step) + " not in [0, " +
                            std::to_string(I.steps) + ")");
  for (std::size_t gi = 1; gi < I.groups.size(); ++gi) {
    Group& g = I.groups[gi];
    if (!g.instance) continue;
    g.last = to_transform(d->xpos + 3 * g.body, d->xmat + 9 * g.body);
    set_transform(g.instance, step, g.last);
  }
}

void RayCaster::commit() {
  Impl& I = *impl_;
  bool changed = false;
  for (std::size_t gi = 1; gi < I.groups.size(); ++gi) {
    if (!I.groups[gi].instance) continue;
    rtcCommitGeometry(I.groups[gi].instance);
    changed = true;
  }
  if (changed) rtcCommitScene(I.top);
}

void RayCaster::exclude_body(int body, bool subtree) {
  Impl& I = *impl_;
  const int nbody = static_cast<int>(I.body_parent.size());
  if (body < 0 || body >= nbody)
    throw std::out_of_range("RayCaster::exclude_body: body " + std::to_string(body) +
                            " not in [0, " + std::to_string(nbody) + ")");
  auto below = [&](int b) {  // b == body or (subtree and body is an ancestor of b)
    if (b == body) return true;
    if (!subtree) return false;
    while (b != 0) {
      b = I.body_parent[b];
      if (b == body) return true;
    }
    return false;
  };
  std::vector<bool> dirty(I.groups.size(), false);
  for (std::size_t i = 0; i < I.geom_body.size(); ++i) {
    const int gi = I.geom_group[i];
    if (gi < 0 || !below(I.geom_body[i])) continue;
    rtcDisableGeometry(rtcGetGeometry(I.groups[gi].scene, I.geom_rtc[i]));
    dirty[gi] = true;
  }
  bool any = false;
  for (std::size_t gi = 0; gi < I.groups.size(); ++gi) {
    if (!dirty[gi]) continue;
    rtcCommitScene(I.groups[gi].scene);
    any = true;
  }
  if (any) rtcCommitScene(I.top);
  I.check("excluding a body");
}

void RayCaster::cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* dirs, int n,
                     float tnear, float tfar, float* dist_out, int* geom_out, int threads) const {
  cast(origins, dirs, nullptr, n, tnear, tfar, dist_out, geom_out, threads);
}

void RayCaster::cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* dirs,
                     const float* times, int n, float tnear, float tfar, float* dist_out,
                     int* geom_out, int threads) const {
  if (n <= 0) return;
  const Impl& I = *impl_;
  auto resolve = [&I](unsigned inst, unsigned geom) {
    if (geom == RTC_INVALID_GEOMETRY_ID || inst >= I.group_of_inst.size()) return -1;
    const Group& g = I.groups[static_cast<std::size_t>(I.group_of_inst[inst])];
    return geom < g.geom_of.size() ? g.geom_of[geom] : -1;
  };
  auto packets = [&](int p0, int p1) {
    for (int p = p0; p < p1; ++p) {
      const int base = 16 * p;
      const int count = std::min(16, n - base);
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      alignas(64) RTCRayHit16 rh;
      alignas(64) int valid[16];
      for (int j = 0; j < 16; ++j) {
        const bool on = j < count;
        valid[j] = on ? -1 : 0;
        const Eigen::Vector3f o = on ? origins[base + j] : Eigen::Vector3f::Zero();
        const Eigen::Vector3f dv = on ? dirs[base + j] : Eigen::Vector3f::UnitX();
        rh.ray.org_x[j] = o.x(), rh.ray.org_y[j] = o.y(), rh.ray.org_z[j] = o.z();
        rh.ray.dir_x[j] = dv.x(), rh.ray.dir_y[j] = dv.y(), rh.ray.dir_z[j] = dv.z();
        rh.ray.tnear[j] = tnear, rh.ray.tfar[j] = tfar,
        rh.ray.time[j] = on && times ? times[base + j] : 0.0f;
        rh.ray.mask[j] = 0xFFFFFFFFu, rh.ray.id[j] = static_cast<unsigned>(j), rh.ray.flags[j] = 0;
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, I.top, &ctx, &rh);
      for (int j = 0; j < count; ++j) {
        const int g = resolve(rh.hit.instID[0][j], rh.hit.geomID[j]);
        dist_out[base + j] = g >= 0 ? rh.ray.tfar[j] : -1.0f;
        geom_out[base + j] = g;
      }
    }
  };
  const int npk = (n + 15) / 16;
  const int th = threads > 0 ? threads : I.config.threads;
  if (th <= 1 || npk < kMinParallelPackets) {
    packets(0, npk);
    return;
  }
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, npk, 8),
                      [&](const tbb::blocked_range<int>& r) { packets(r.begin(), r.end()); });
  };
  I.arena(th).execute(run);
}

int RayCaster::num_geoms() const {
  return static_cast<int>(impl_->geom_body.size());
}

int RayCaster::num_instances() const {
  int n = 0;
  for (std::size_t gi = 1; gi < impl_->groups.size(); ++gi)
    n += impl_->groups[gi].instance != nullptr;
  return n;
}

std::vector<int> RayCaster::instance_bodies() const {
  std::vector<int> out;
  for (std::size_t gi = 1; gi < impl_->groups.size(); ++gi)
    if (impl_->groups[gi].instance) out.push_back(impl_->groups[gi].body);
  return out;
}

const std::vector<int>& RayCaster::skipped_geoms() const {
  return impl_->skipped;
}

}  // namespace dynobs::sim
