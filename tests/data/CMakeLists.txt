# Real-sensor data in and exchange formats out (prefix Data): KITTI / SemanticKITTI import, on
# sequences the tests write themselves.
file(GLOB DYNOBS_DATA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_data_tests ${DYNOBS_DATA_TEST_SOURCES})
target_link_libraries(dynobs_data_tests PRIVATE dynobs_app dynobs_test_support GTest::gtest_main)
gtest_discover_tests(dynobs_data_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(dynobs_data_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
