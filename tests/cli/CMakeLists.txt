# End-to-end tests of the dynobs executable: every command's --help, recordings, determinism,
# perceive/score on recordings, clear errors for bad input, resumable sweeps.
if(NOT TARGET dynobs)
  return()
endif()
add_executable(dynobs_cli_tests test_cli.cpp)
target_link_libraries(dynobs_cli_tests PRIVATE dynobs_test_support GTest::gtest_main)
target_compile_definitions(dynobs_cli_tests PRIVATE DYNOBS_BIN="$<TARGET_FILE:dynobs>"
                                                    DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
add_dependencies(dynobs_cli_tests dynobs)
gtest_discover_tests(dynobs_cli_tests DISCOVERY_TIMEOUT 60)
