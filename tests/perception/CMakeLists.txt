# Unit and end-to-end tests of dynobs_perception (prefix Perception).
file(GLOB DYNOBS_PERCEPTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(perception_tests ${DYNOBS_PERCEPTION_TEST_SOURCES})
target_link_libraries(perception_tests PRIVATE dynobs_perception GTest::gtest_main)
target_include_directories(perception_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(perception_tests DISCOVERY_TIMEOUT 60)
