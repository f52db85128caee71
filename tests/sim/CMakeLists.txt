# dynobs_sim_tests: every tests/sim/test_*.cpp in one executable (LiDAR, ray caster, world, ...).
file(GLOB DYNOBS_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT TARGET dynobs_sim OR NOT DYNOBS_SIM_TESTS)
  return()
endif()
add_executable(dynobs_sim_tests ${DYNOBS_SIM_TESTS})
target_include_directories(dynobs_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynobs_sim_tests PRIVATE dynobs_sim GTest::gtest_main)
target_compile_definitions(dynobs_sim_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
# A timeout on every test: geometry that hangs a loop fails instead of blocking CI.
gtest_discover_tests(dynobs_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
