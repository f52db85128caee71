# A project outside the dynobs tree that uses the installed perception library.
cmake_minimum_required(VERSION 3.25)
project(dynobs_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(dynobs 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dynobs::perception)
