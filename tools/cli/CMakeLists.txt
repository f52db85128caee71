# The dynobs executable: main + one cmd_<name>.cpp per subcommand (each registers itself), flags
# parsed by CLI11. Commands call dynobs_app only; videos and the view go through the drawing
# module below, so the executable links no GL, GLFW or libav and loads them only to draw.
file(GLOB DYNOBS_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(dynobs main.cpp command.cpp ${DYNOBS_COMMANDS})
target_link_libraries(dynobs PRIVATE dynobs_app_bag dynobs_app CLI11::CLI11)

# libdynobs_draw.so: dynobs_app_view (OSMesa, MuJoCo's renderer, libav, GLFW) behind one entry
# point, dlopen-ed by app/draw.cpp. Its copies of the static libraries stay private to it.
add_library(dynobs_draw MODULE draw_module.cpp)
target_link_libraries(dynobs_draw PRIVATE dynobs_app_view)
target_link_options(dynobs_draw PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic -Wl,--no-undefined)
set_target_properties(dynobs_draw PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(dynobs dynobs_draw)
# dynobs --version: the project version and the git revision of the sources, taken at every build.
add_custom_target(
  dynobs_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${DYNOBS_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
  COMMENT "git revision for dynobs --version")
add_dependencies(dynobs dynobs_git_revision)
target_include_directories(dynobs PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(dynobs PRIVATE DYNOBS_VERSION="${PROJECT_VERSION}")
# build/dynobs: the path the README uses.
set_target_properties(dynobs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The data the executable finds beside itself (app/data_files.hpp): in the build tree
# build/share/dynobs/* link to the sources, installed they are copies under PREFIX/share/dynobs.
include(GNUInstallDirs)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/dynobs)
foreach(item scenarios scenes tools/plot_speed.py tools/plot_mota.py tools/plot_sweep.py
             tools/plot_faults.py tools/plot_common.py)
  get_filename_component(name ${item} NAME)
  file(CREATE_LINK ${DYNOBS_SOURCE_DIR}/${item} ${CMAKE_BINARY_DIR}/share/dynobs/${name} SYMBOLIC)
endforeach()
install(TARGETS dynobs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS dynobs_draw LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dynobs)
install(DIRECTORY ${DYNOBS_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/dynobs
        FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${DYNOBS_SOURCE_DIR}/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/dynobs)
install(PROGRAMS ${DYNOBS_SOURCE_DIR}/tools/plot_speed.py ${DYNOBS_SOURCE_DIR}/tools/plot_mota.py
                 ${DYNOBS_SOURCE_DIR}/tools/plot_sweep.py ${DYNOBS_SOURCE_DIR}/tools/plot_faults.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dynobs)
install(FILES ${DYNOBS_SOURCE_DIR}/tools/plot_common.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dynobs)
