# The dynobs Python module imported by Debian's python3 with numpy: recordings, the pipeline on
# arrays (the same tracks as dynobs perceive), perceive and score as the executable does them.
if(NOT TARGET dynobs_python OR NOT TARGET dynobs)
  return()
endif()
add_test(NAME Python.Module COMMAND ${DYNOBS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_dynobs.py)
set_tests_properties(
  Python.Module
  PROPERTIES ENVIRONMENT
             "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DYNOBS_BIN=$<TARGET_FILE:dynobs>"
             TIMEOUT 300)
