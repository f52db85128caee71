# dynobs_app: what the commands share — scenario runs (sim -> perceive -> score in one process),
# experiment tables, sweeps, progress reporting.
file(GLOB DYNOBS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_app STATIC ${DYNOBS_APP_SOURCES})
target_include_directories(dynobs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_app PUBLIC dynobs_sim dynobs_perception dynobs_io dynobs_eval)
target_compile_definitions(dynobs_app PRIVATE DYNOBS_VERSION="${PROJECT_VERSION}" DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
