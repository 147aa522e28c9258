# libFuzzer targets (tests/fuzz/README.md): clang only, with ASan and UBSan.
# Configure with -DHUBLAB_FUZZ=ON and clang (scripts/fuzz.sh does).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "hublab: HUBLAB_FUZZ needs clang (CXX=clang++)")
endif()
foreach(target fuzz_scenario fuzz_policy_spec fuzz_session fuzz_results_file)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE hublab_core)
endforeach()
target_link_libraries(fuzz_results_file PRIVATE hublab_native)
