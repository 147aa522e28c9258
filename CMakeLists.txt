# hublab: Hidden Utility Bandits and Active Teacher Selection.
# One C++ core (core/) that builds natively and under Emscripten; the native
# command-line program (native/) and the Catch2 suites (tests/).
cmake_minimum_required(VERSION 3.20)
project(hublab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HUBLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HUBLAB_BUILD_TESTS "Build the Catch2 suites" ON)

include(cmake/Dependencies.cmake)

if(HUBLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EMSCRIPTEN)
  # C++ exceptions must be enabled at compile and link time, or catch never catches.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions -sALLOW_MEMORY_GROWTH=1 -sASSERTIONS=0)
else()
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()

add_subdirectory(core)
if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  add_subdirectory(native)
endif()
if(HUBLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
