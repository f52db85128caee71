# Tests of dynobs_io (prefix Io): formats, round trips, errors, determinism, atomic writes.
file(GLOB DYNOBS_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_io_tests ${DYNOBS_IO_TEST_SOURCES})
target_link_libraries(dynobs_io_tests PRIVATE dynobs_io dynobs_test_support GTest::gtest_main)
# A timeout on every test: an input that hangs a reader fails instead of blocking CI.
gtest_discover_tests(dynobs_io_tests PROPERTIES TIMEOUT 60)
target_compile_definitions(dynobs_io_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
