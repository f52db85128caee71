# dynobs_app: the use cases the commands run — scenario runs (sim -> perceive -> score in one
# process), recordings, perceiving and scoring files, experiment tables, sweeps, scan patterns,
# progress reporting. No rendering: tests and tools that link it never load OSMesa or GLFW.
file(GLOB DYNOBS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynobs_app STATIC ${DYNOBS_APP_SOURCES})
target_include_directories(dynobs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dynobs_app PUBLIC dynobs_sim dynobs_perception dynobs_io dynobs_eval)
include(GNUInstallDirs)
target_compile_definitions(dynobs_app PRIVATE DYNOBS_VERSION="${PROJECT_VERSION}"
                                              DYNOBS_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# draw.cpp loads the drawing module (libdynobs_draw.so, tools/cli) with dlopen.
target_link_libraries(dynobs_app PRIVATE ${CMAKE_DL_LIBS})

# dynobs_app_view: the use cases that draw — videos and stills of a run, the live view, and the
# one overlay they share. The dynobs executable reaches them through libdynobs_draw.so (draw.hpp).
file(GLOB DYNOBS_APP_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/view/*.cpp)
add_library(dynobs_app_view STATIC ${DYNOBS_APP_VIEW_SOURCES})
target_link_libraries(dynobs_app_view PUBLIC dynobs_app dynobs_render dynobs_viewer)

# dynobs_app_bag: the use cases that speak ROS 1 bags — import and export (dynobs import bag,
# dynobs export bag). Apart so that nothing else loads the ROS libraries.
file(GLOB DYNOBS_APP_BAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/bag/*.cpp)
add_library(dynobs_app_bag STATIC ${DYNOBS_APP_BAG_SOURCES})
target_link_libraries(dynobs_app_bag PUBLIC dynobs_app PRIVATE dynobs_bag)
