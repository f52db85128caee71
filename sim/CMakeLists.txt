# dynobs_sim: MuJoCo world, actors, quadrotor and controller, AVIA scan model, Embree ray caster.
file(GLOB DYNOBS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT DYNOBS_SIM_SOURCES)
  return()
endif()
add_library(dynobs_sim STATIC ${DYNOBS_SIM_SOURCES})
target_include_directories(dynobs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_sim PUBLIC dynobs_perception mujoco::mujoco embree TBB::tbb)
