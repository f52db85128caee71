# dynobs_util: header-only text parsing and parameter tables shared by every layer (std only).
include(GNUInstallDirs)
add_library(dynobs_util INTERFACE)
target_include_directories(
  dynobs_util INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/util/include>
                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# dynobs_perception: the paper's pipeline. Eigen only.
file(GLOB DYNOBS_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_perception STATIC ${DYNOBS_PERCEPTION_SOURCES})
target_include_directories(
  dynobs_perception PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dynobs_perception PUBLIC dynobs_util Eigen3::Eigen)

# Installed as a CMake package: find_package(dynobs) gives dynobs::perception (and dynobs::util).
set_target_properties(dynobs_perception PROPERTIES EXPORT_NAME perception)
set_target_properties(dynobs_util PROPERTIES EXPORT_NAME util)
add_library(dynobs::perception ALIAS dynobs_perception)
add_library(dynobs::util ALIAS dynobs_util)
install(TARGETS dynobs_perception dynobs_util EXPORT dynobsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ util/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(DYNOBS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dynobs)
install(EXPORT dynobsTargets NAMESPACE dynobs:: DESTINATION ${DYNOBS_CMAKE_DIR})
include(CMakePackageConfigHelpers)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dynobsConfig.cmake
     "include(CMakeFindDependencyMacro)\n"
     "find_dependency(Eigen3 3.4 NO_MODULE)\n"
     "include(\${CMAKE_CURRENT_LIST_DIR}/dynobsTargets.cmake)\n")
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dynobsConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dynobsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dynobsConfigVersion.cmake DESTINATION ${DYNOBS_CMAKE_DIR})
