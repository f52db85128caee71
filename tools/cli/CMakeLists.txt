# The dynobs executable: main + one cmd_<name>.cpp per subcommand (each registers itself), flags
# parsed by CLI11. Commands call dynobs_app only (and dynobs_app_view for videos and the view).
file(GLOB DYNOBS_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(dynobs main.cpp command.cpp ${DYNOBS_COMMANDS})
target_link_libraries(dynobs PRIVATE dynobs_app_view dynobs_app CLI11::CLI11)
# build/dynobs: the path the README uses.
set_target_properties(dynobs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
