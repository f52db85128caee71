# dynobs_render: off-screen frames (OSMesa + MuJoCo), overlay, PNG stills and MP4 video.
# dynobs_viewer: the GLFW live viewer, a separate library so off-screen binaries never link
# GLFW / GLVND (libGL before OSMesa makes glGetString return NULL).
add_library(dynobs_render STATIC
  src/camera.cpp
  src/color.cpp
  src/gl_api.cpp
  src/overlay.cpp
  src/offscreen_context.cpp
  src/overlay_painter.cpp
  src/png.cpp
  src/scene_renderer.cpp
  src/video_writer.cpp
)
target_include_directories(dynobs_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OSMesa first: it is the only GL library an off-screen binary links.
target_link_libraries(dynobs_render PUBLIC PkgConfig::OSMESA dynobs_perception mujoco::mujoco
                                           Eigen3::Eigen PRIVATE PkgConfig::LIBAV)

# The live viewer: GLFW window; frames still come from dynobs_render (OSMesa), so it adds no GL
# library at link time (GLFW loads libGL.so.1 itself when a window opens).
add_library(dynobs_viewer STATIC src/viewer.cpp)
target_include_directories(dynobs_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dynobs_viewer PUBLIC dynobs_render PRIVATE glfw)
