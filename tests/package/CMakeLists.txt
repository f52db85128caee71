# find_package(dynobs) from a project outside the tree: install this build into a prefix, then
# configure, build and run tests/package/consumer against it.
add_test(NAME Package.FindPackageGivesThePerceptionLibrary
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.cmake)
set_tests_properties(Package.FindPackageGivesThePerceptionLibrary PROPERTIES TIMEOUT 300)
