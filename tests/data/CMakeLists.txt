# Real-sensor data in and exchange formats out (prefix Data): time fields and poses of real
# recordings, ROS 1 bag import (PointCloud2, livox_ros_driver/CustomMsg, Odometry, /tf) and
# export, KITTI / SemanticKITTI import, the sim -> bag -> import -> perceive round trip. The tests
# write their own small bags with Debian's rosbag, and their own KITTI files.
if(NOT TARGET dynobs_app_bag)
  return()
endif()
file(GLOB DYNOBS_DATA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_data_tests ${DYNOBS_DATA_TEST_SOURCES})
target_link_libraries(dynobs_data_tests PRIVATE dynobs_app_bag dynobs_bag dynobs_ros1
                                                dynobs_test_support GTest::gtest_main)
gtest_discover_tests(dynobs_data_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(dynobs_data_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
