cmake_minimum_required(VERSION 3.25)
project(dynobs VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(DYNOBS_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(DYNOBS_WERROR)
  add_compile_options(-Werror)
endif()
# Sanitized builds (tools/sanitize, tools/fuzz; their own build directory, never build/).
option(DYNOBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DYNOBS_FUZZ "Also build the libFuzzer targets of tests/fuzz (clang; implies DYNOBS_SANITIZE)"
       OFF)
if(DYNOBS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DYNOBS_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  set(DYNOBS_SANITIZE ON)
endif()
if(DYNOBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Perception: Eigen only (no simulator, renderer or windowing headers).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Simulator, sensor, renderer, video, configuration.
find_package(mujoco REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# Formats of the ecosystem (tools/ only): PCD through PCL's I/O.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# Tests and benchmarks.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()
set(DYNOBS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(tools)
if(NOT DYNOBS_SANITIZE)
  add_subdirectory(python)  # an ASan module would need the runtime preloaded into python
endif()
add_subdirectory(tests)
if(DYNOBS_FUZZ)
  # libFuzzer's coverage instrumentation in the libraries the readers live in (the fuzz targets
  # get it from -fsanitize=fuzzer); the test executables do without it.
  foreach(lib dynobs_perception dynobs_sim dynobs_io)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()
