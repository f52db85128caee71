# GoogleTest suites, one folder per library. Each registers its tests with gtest_discover_tests.
include(GoogleTest)
set(DYNOBS_TEST_PARTS support util perception sim io eval render app data cli python package
    regression slurm)
if(DYNOBS_SANITIZE)
  # A sanitized build (tools/sanitize) holds the library suites and the fuzz targets only.
  set(DYNOBS_TEST_PARTS support util perception sim io eval fuzz)
endif()
foreach(part ${DYNOBS_TEST_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(DYNOBS_SANITIZE)
  # `cmake --build DIR --target sanitized_tests`: what tools/sanitize runs, built in one go.
  add_custom_target(sanitized_tests DEPENDS dynobs_test_support_tests dynobs_util_tests
                    perception_tests dynobs_sim_tests dynobs_io_tests dynobs_eval_tests)
  if(DYNOBS_FUZZ)
    add_dependencies(sanitized_tests fuzzers)
  endif()
endif()
