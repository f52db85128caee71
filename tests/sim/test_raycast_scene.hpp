// Test helpers for the LiDAR and ray-caster suites: MJCF strings loaded through a MuJoCo VFS.
#pragma once

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace lidar_test {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF string (MuJoCo 2.2.2 has no load-from-string: write it into a heap VFS).
inline ModelPtr load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("cannot create VFS file");
  const int i = mj_findFileVFS(vfs.get(), "scene.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MJCF: ") + err);
  return ModelPtr(m);
}

/// mjData with kinematics computed at the reference configuration.
inline DataPtr make_data(const mjModel* m) {
  DataPtr d(mj_makeData(m));
  mj_kinematics(m, d.get());
  return d;
}

/// Geom id by name, or throws.
inline int geom_id(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_GEOM, name);
  if (id < 0) throw std::runtime_error(std::string("no geom ") + name);
  return id;
}

/// Body id by name, or throws.
inline int body_id(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  if (id < 0) throw std::runtime_error(std::string("no body ") + name);
  return id;
}

}  // namespace lidar_test
