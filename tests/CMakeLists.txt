# The Catch2 suites mirror the source tree (tests/belief tests core/belief, ...)
# and share one test main. The same core suite builds natively and, under
# Emscripten, as wasm that ctest runs under node; native/ has its own
# command-line tests.
add_library(hublab_test_main OBJECT test_main.cpp)
target_link_libraries(hublab_test_main PUBLIC hublab_vendor)

# Every *_test.cpp below tests/ (tests/fuzz holds libFuzzer targets, not tests):
# a new test file needs no line here.
file(GLOB_RECURSE hublab_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(hublab_core_tests support/small_scenarios.cpp ${hublab_test_sources})
target_include_directories(hublab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hublab_core_tests PRIVATE hublab_core hublab_test_main)
if(EMSCRIPTEN)
  # The suite allocates more than the default 16 MiB heap.
  target_link_options(hublab_core_tests PRIVATE -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node)
endif()
catch_discover_tests(hublab_core_tests TEST_PREFIX "core: ")

if(NOT EMSCRIPTEN)
  add_test(NAME "native: command-line interface"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/cli_test.sh $<TARGET_FILE:hublab>)
  add_test(NAME "native: files, devices, paths and writers"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/files_test.sh $<TARGET_FILE:hublab>)
  add_test(NAME "native: scripts/beta-profiles.py (known against hidden betas over every profile)"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/beta_profiles_test.sh $<TARGET_FILE:hublab>)
endif()
if(NOT EMSCRIPTEN)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME "docs: ARCHITECTURE.md's layer table against the includes and imports"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/architecture_test.py ${PROJECT_SOURCE_DIR})
endif()
if(NOT EMSCRIPTEN AND NOT HUBLAB_SANITIZE)
  # Peak RSS means nothing under the sanitizers' shadow memory.
  add_test(NAME "native: memory estimate against peak RSS"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/memory_estimate_test.sh $<TARGET_FILE:hublab>)
endif()
