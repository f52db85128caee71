# Google Benchmark executables, one per bench_<name>.cpp. Run with
#   build/tools/bench/bench_<name> --benchmark_format=json --benchmark_out=results/bench_<name>.json
file(GLOB DYNOBS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${DYNOBS_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  foreach(lib dynobs_perception dynobs_sim dynobs_io dynobs_eval dynobs_render dynobs_app)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
endforeach()

# bench_vs_pcl: the perception stages against PCL's filters, segmentation, features and kd-tree,
# and nanoflann (header only), on the same clouds. Only this benchmark links them.
find_package(PCL 1.13 REQUIRED COMPONENTS common filters kdtree search sample_consensus segmentation
                                          features)
find_package(nanoflann REQUIRED)
target_include_directories(bench_vs_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_vs_pcl PRIVATE ${PCL_LIBRARIES} nanoflann::nanoflann)
