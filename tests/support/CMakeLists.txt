# dynobs_test_support: what the test suites share (the temporary-directory helper), and its tests.
add_library(dynobs_test_support INTERFACE)
target_include_directories(dynobs_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynobs_test_support INTERFACE GTest::gtest)

add_executable(dynobs_test_support_tests temp_dir_test.cpp)
target_link_libraries(dynobs_test_support_tests PRIVATE dynobs_test_support GTest::gtest_main)
gtest_discover_tests(dynobs_test_support_tests)
