# The dynobs Python module (pybind11, Debian's python3-pybind11 and python3-dev): the perception
# pipeline on numpy arrays, recordings, perceiving a recording directory and scoring, over the same
# libraries the executable uses. Built into build/python/dynobs.*.so; tests/python imports it.
# Debian's python3 (with Debian's numpy), not whichever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the dynobs module is for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "dynobs Python module: not built (needs python3-dev and python3-pybind11)")
  return()
endif()
# NO_EXTRAS: no LTO (its serial-link notice would be the one warning of the build) and no strip.
pybind11_add_module(dynobs_python MODULE NO_EXTRAS dynobs_module.cpp)
set_target_properties(dynobs_python PROPERTIES OUTPUT_NAME dynobs LIBRARY_OUTPUT_DIRECTORY
                                                                 ${CMAKE_BINARY_DIR}/python)
target_link_libraries(dynobs_python PRIVATE dynobs_app)
# The interpreter the module is for, for tests/python.
set(DYNOBS_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "")
