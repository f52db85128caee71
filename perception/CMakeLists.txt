# dynobs_perception: the paper's pipeline. Eigen + nanoflann only.
file(GLOB DYNOBS_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_perception STATIC ${DYNOBS_PERCEPTION_SOURCES})
target_include_directories(dynobs_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_perception PUBLIC Eigen3::Eigen nanoflann::nanoflann)
