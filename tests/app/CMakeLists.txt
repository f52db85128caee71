# The use cases' own outputs that need no simulation (prefix App): the experiment tables' layout.
file(GLOB DYNOBS_APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_app_tests ${DYNOBS_APP_TEST_SOURCES})
target_link_libraries(dynobs_app_tests PRIVATE dynobs_app GTest::gtest_main)
gtest_discover_tests(dynobs_app_tests DISCOVERY_TIMEOUT 60)
