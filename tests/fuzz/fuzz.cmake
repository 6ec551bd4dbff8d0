# libFuzzer targets: the scene parser and the CSV waveform reader.
# Needs clang; configure a build of its own, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHB_FUZZ=ON -DHB_SANITIZE=ON -DHB_WERROR=OFF
#   cmake --build build-fuzz --target fuzz_scene fuzz_csv
#   build-fuzz/tests/fuzz_scene -max_total_time=30 tests/fuzz/corpus/scene
# The library objects get -fsanitize=fuzzer-no-link (coverage feedback); the targets link
# libFuzzer's main.  .ci/run runs a 30 s smoke of each; bench/stress_fuzz.sh 10^6 runs.
option(HB_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(HB_FUZZ AND TARGET hyperbubble_lib)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HB_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  target_compile_options(hb_runtime_obj PRIVATE -fsanitize=fuzzer-no-link)
  foreach(_f fuzz_scene fuzz_csv)
    add_executable(${_f} ${CMAKE_CURRENT_LIST_DIR}/${_f}.c)
    target_link_libraries(${_f} PRIVATE hyperbubble_lib m)
    target_include_directories(${_f} PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../../src/lib)
    target_compile_options(${_f} PRIVATE ${HB_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${_f} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${_f} PROPERTIES LINKER_LANGUAGE CXX)
  endforeach()
endif()
