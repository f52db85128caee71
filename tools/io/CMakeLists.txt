# dynobs_io: the file formats (PCD frames, TUM poses, gt.csv, tracks.csv, frames.csv, meta.yaml,
# Livox scan-pattern CSV, perception parameter files) and the scenario file, read into the typed
# structs of dynobs_sim and dynobs_perception. No renderer or windowing dependencies; YAML stays
# private.
file(GLOB DYNOBS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_io STATIC ${DYNOBS_IO_SOURCES})
target_include_directories(dynobs_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# PCD goes through PCL's I/O (pcl_io, pcl_common: the component targets, not ${PCL_LIBRARIES},
# which would add VTK's and Qt's targets to every link line).
target_link_libraries(dynobs_io PUBLIC dynobs_sim dynobs_perception Eigen3::Eigen pcl_common
                      PRIVATE pcl_io yaml-cpp)
