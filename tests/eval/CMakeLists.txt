# Tests of dynobs_eval (prefix Eval): CLEAR MOT reference cases, errors, metrics, JSON.
file(GLOB DYNOBS_EVAL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dynobs_eval_tests ${DYNOBS_EVAL_TEST_SOURCES})
target_link_libraries(dynobs_eval_tests PRIVATE dynobs_eval dynobs_test_support GTest::gtest_main)
gtest_discover_tests(dynobs_eval_tests)
# tools/miss_causes.py on a hand-built run directory with known classes, and on bad input.
add_test(NAME Eval.MissCausesTool COMMAND /usr/bin/python3
                                          ${CMAKE_CURRENT_SOURCE_DIR}/test_miss_causes.py)
