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
