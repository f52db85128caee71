# The shared infrastructure headers: text parsing, parameter tables, RNG.
file(GLOB DYNOBS_UTIL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_util_tests ${DYNOBS_UTIL_TEST_SOURCES})
target_link_libraries(dynobs_util_tests PRIVATE dynobs_util dynobs_test_support GTest::gtest_main)
gtest_discover_tests(dynobs_util_tests)
