# libFuzzer targets, one per reader (fuzz_<target>.cpp, seed corpus in corpus/<target>/). Built
# only with -DDYNOBS_FUZZ=ON (clang; the whole build is then sanitized, and the libraries carry
# libFuzzer's coverage instrumentation), run by tools/fuzz. ctest replays each seed corpus
# once (label fuzz), so the sanitized suite of tools/sanitize covers them too.
if(NOT DYNOBS_FUZZ)
  return()
endif()
file(GLOB DYNOBS_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(DYNOBS_FUZZ_TARGETS "")
foreach(source ${DYNOBS_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" target ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dynobs_io)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE DYNOBS_SOURCE_DIR="${DYNOBS_SOURCE_DIR}")
  add_test(NAME Fuzz.corpus_${target}
           COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(Fuzz.corpus_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  list(APPEND DYNOBS_FUZZ_TARGETS ${name})
endforeach()
# `cmake --build DIR --target fuzzers` builds them all.
add_custom_target(fuzzers DEPENDS ${DYNOBS_FUZZ_TARGETS})
