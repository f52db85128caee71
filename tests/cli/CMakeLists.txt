# End-to-end tests of the dynobs executable: every command's --help, recordings, determinism,
# perceive/score on recordings, clear errors for bad input, resumable sweeps (test_cli.cpp); what
# a careless or hurried user can do to a command, which must never lose data or lie (trust_*).
if(NOT TARGET dynobs)
  return()
endif()
include(GNUInstallDirs)
add_executable(dynobs_cli_tests test_cli.cpp)
target_link_libraries(dynobs_cli_tests PRIVATE dynobs_test_support dynobs_io GTest::gtest_main)
target_compile_definitions(
  dynobs_cli_tests PRIVATE DYNOBS_BIN="$<TARGET_FILE:dynobs>" DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}"
                           DYNOBS_DRAW_MODULE_FILE="$<TARGET_FILE:dynobs_draw>"
                           DYNOBS_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
add_dependencies(dynobs_cli_tests dynobs)
gtest_discover_tests(dynobs_cli_tests DISCOVERY_TIMEOUT 60)

file(GLOB DYNOBS_CLI_TRUST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trust_*_test.cpp)
add_executable(dynobs_cli_trust_tests ${DYNOBS_CLI_TRUST_TESTS})
target_link_libraries(dynobs_cli_trust_tests PRIVATE dynobs_test_support GTest::gtest_main)
target_compile_definitions(dynobs_cli_trust_tests PRIVATE DYNOBS_BIN="$<TARGET_FILE:dynobs>"
                                                          DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
add_dependencies(dynobs_cli_trust_tests dynobs)
# Every test has a timeout: a hang (an endless loop on odd input) fails instead of blocking CI.
gtest_discover_tests(dynobs_cli_trust_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
