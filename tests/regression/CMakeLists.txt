# Scenario regressions: each shipped scenario at its fixed seed and short duration must stay at or
# above the thresholds in its `regression:` block. The full tables run under `ctest -L experiments`.
if(NOT TARGET dynobs_app)
  return()
endif()
add_executable(dynobs_regression_tests test_regression.cpp)
target_link_libraries(dynobs_regression_tests PRIVATE dynobs_app GTest::gtest_main)
target_compile_definitions(dynobs_regression_tests PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
gtest_discover_tests(dynobs_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression)

# The README's Results: the reporting seeds 6-10 (parameters are chosen on seeds 1-5).
add_test(NAME Experiments.Table2
         COMMAND dynobs table2 --seeds 6..10 --scenarios
                 table2_pedestrians,table2_cuboid,table2_cuboids3,static_only,crossing_stop_go,cuboids_fast_slow,crowd,terrain,fast_low_static,tilted_static_avia
                 --out ${CMAKE_BINARY_DIR}/results --quiet)
add_test(NAME Experiments.Table3
         COMMAND dynobs table3 --seeds 6..10 --out ${CMAKE_BINARY_DIR}/results-table3 --quiet)
set_tests_properties(Experiments.Table2 Experiments.Table3 PROPERTIES LABELS experiments TIMEOUT 3600)
