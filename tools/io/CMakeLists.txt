# dynobs_io: the stable recording formats of DESIGN.md (PCD frames, TUM poses, gt.csv, tracks.csv,
# frames.csv, meta.yaml). No simulator, renderer or windowing dependencies.
file(GLOB DYNOBS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_io STATIC ${DYNOBS_IO_SOURCES})
target_include_directories(dynobs_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_io PUBLIC dynobs_perception Eigen3::Eigen PRIVATE yaml-cpp)
