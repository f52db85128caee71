# GoogleTest suites, one folder per library. Each registers its tests with gtest_discover_tests.
include(GoogleTest)
foreach(part support util perception sim io eval render app data cli python package regression slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
