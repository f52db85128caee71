# dynobs_util: header-only text parsing and parameter tables shared by every layer (std only).
add_library(dynobs_util INTERFACE)
target_include_directories(dynobs_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/util/include)

# dynobs_perception: the paper's pipeline. Eigen only.
file(GLOB DYNOBS_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_perception STATIC ${DYNOBS_PERCEPTION_SOURCES})
target_include_directories(dynobs_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_perception PUBLIC dynobs_util Eigen3::Eigen)
