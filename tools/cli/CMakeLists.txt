# The dynobs executable: main + one cmd_<name>.cpp per subcommand (each registers itself).
file(GLOB DYNOBS_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(dynobs_cli_args STATIC args.cpp)
target_include_directories(dynobs_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(dynobs main.cpp ${DYNOBS_COMMANDS})
# Commands call dynobs_app only (and dynobs_app_view for videos and the live view).
target_link_libraries(dynobs PRIVATE dynobs_cli_args dynobs_app_view dynobs_app)
target_compile_definitions(dynobs PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
# build/dynobs: the path the README uses.
set_target_properties(dynobs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
