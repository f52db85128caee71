// A small MJCF world for the render tests, loaded from memory through MuJoCo's VFS.
#pragma once

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace dynobs::render::testing {

/// Floor, a static crate (box, centre (3,-1,0.5), half size 0.5), a "person" capsule (axis x=3,
/// y=1, z 0.3..1.5, radius 0.25) and a free "drone" body at (0,0,1.5). Neutral colours, so
/// saturated red / green pixels can only come from the overlay.
inline const char* kTestSceneXml = R"(
<mujoco model="render_test">
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.3 0.35" rgb2="0.25 0.25 0.3"
             width="64" height="64"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" material="grid"/>
    <body name="crate" pos="3 -1 0.5">
      <geom type="box" size="0.5 0.5 0.5" rgba="0.35 0.35 0.6 1"/>
    </body>
    <body name="person" pos="3 1 0">
      <geom type="capsule" fromto="0 0 0.3 0 0 1.5" size="0.25" rgba="0.55 0.45 0.4 1"/>
    </body>
    <body name="drone" pos="0 0 1.5">
      <freejoint/>
      <geom type="box" size="0.15 0.15 0.04" rgba="0.2 0.2 0.2 1"/>
    </body>
  </worldbody>
</mujoco>)";

/// Loads MJCF text through a heap-allocated VFS (mjVFS is ~2 MB). Throws with MuJoCo's message.
inline mjModel* load_model_from_string(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("cannot create the VFS file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  return m;
}

/// Model + data of kTestSceneXml after mj_forward, freed on destruction.
struct TestWorld {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  TestWorld() : m(load_model_from_string(kTestSceneXml)), d(mj_makeData(m)) { mj_forward(m, d); }
  ~TestWorld() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  TestWorld(const TestWorld&) = delete;
  TestWorld& operator=(const TestWorld&) = delete;
};

}  // namespace dynobs::render::testing
