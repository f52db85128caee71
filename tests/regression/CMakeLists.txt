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

# The README's Table 2 figures (the pedestrian table and "MOTA (%) on every scenario") must be what
# Experiments.Table2 writes: the checker on its own (a matching table passes; changed figures and a
# missing cell are named with their README line), then on the real run.
set(readme_check ${CMAKE_CURRENT_SOURCE_DIR}/readme_check)
add_test(NAME Readme.Table2CheckAcceptsMatchingFigures
         COMMAND /usr/bin/python3 ${DYNOBS_SOURCE_DIR}/tools/check_readme_table2.py
                 ${readme_check}/README.md ${readme_check}/table2.json)
add_test(NAME Readme.Table2CheckNamesEachMismatch
         COMMAND /usr/bin/python3 ${DYNOBS_SOURCE_DIR}/tools/check_readme_table2.py
                 ${readme_check}/README.md ${readme_check}/table2_off.json)
set_tests_properties(
  Readme.Table2CheckNamesEachMismatch
  PROPERTIES
    PASS_REGULAR_EXPRESSION
    "README.md:15: table2_pedestrians / dynobs: README 90.2 ± 2.8, table 90.6 ± 2.1\n.*README.md:16: s2 / baseline-nn: not in .*\n.*README.md:9: table2_pedestrians / dynobs / latency: README 0.6 ± 0.36, table 0.55 ± 0.36\n.*4 figure\\(s\\) of the README differ"
)
set_tests_properties(Experiments.Table2 PROPERTIES FIXTURES_SETUP table2_results)
add_test(NAME Experiments.Table2MatchesReadme
         COMMAND /usr/bin/python3 ${DYNOBS_SOURCE_DIR}/tools/check_readme_table2.py
                 ${DYNOBS_SOURCE_DIR}/README.md ${CMAKE_BINARY_DIR}/results/table2.json)
set_tests_properties(Experiments.Table2MatchesReadme PROPERTIES LABELS experiments
                                                                FIXTURES_REQUIRED table2_results)
