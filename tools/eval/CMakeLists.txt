# dynobs_eval: scoring against ground truth (CLEAR MOT, motion errors, point metrics, latency, JSON).
file(GLOB DYNOBS_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_eval STATIC ${DYNOBS_EVAL_SOURCES})
target_include_directories(dynobs_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_eval PUBLIC dynobs_io dynobs_perception Eigen3::Eigen
                                          nlohmann_json::nlohmann_json)
