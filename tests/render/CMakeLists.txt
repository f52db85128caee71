# Render tests (prefix Render): headless, OSMesa software GL; the viewer test starts its own Xvfb.
add_executable(render_tests
  render_camera_test.cpp
  render_frame_test.cpp
  render_overlay_test.cpp
  render_output_test.cpp
)
target_link_libraries(render_tests PRIVATE dynobs_render dynobs_test_support GTest::gtest_main)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# Separate binary: the viewer links GLFW, the off-screen tests above must not.
add_executable(render_viewer_tests render_viewer_test.cpp)
target_link_libraries(render_viewer_tests PRIVATE dynobs_viewer GTest::gtest_main glfw)
gtest_discover_tests(render_viewer_tests DISCOVERY_TIMEOUT 60)
