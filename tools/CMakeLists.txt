# Parts only tools use, each its own library, then the dynobs executable.
foreach(part io bag eval render app cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
