# Tests of dynobs_app that need no simulation (prefix App): the output-path plan every command
# checks before it starts, the experiment tables' layout, and the sweep machinery — seed lists,
# sweep plans, result files and their merge, the summary statistics, the Slurm command lines and
# scripts, running programs.
if(NOT TARGET dynobs_app)
  return()
endif()
file(GLOB DYNOBS_APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_app_tests ${DYNOBS_APP_TEST_SOURCES})
target_link_libraries(dynobs_app_tests PRIVATE dynobs_app dynobs_test_support GTest::gtest_main)
target_compile_definitions(dynobs_app_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
gtest_discover_tests(dynobs_app_tests DISCOVERY_TIMEOUT 60)
