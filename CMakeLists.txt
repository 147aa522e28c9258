# hublab: Hidden Utility Bandits and Active Teacher Selection.
# One C++ core (core/) that builds natively and under Emscripten; the native
# command-line program (native/), the WebAssembly module (wasm/) and the
# Catch2 suites (tests/).
#
# Used from another CMake project, hublab is the target hublab::core, either
# installed (find_package(hublab)) or as a subdirectory / FetchContent
# (add_subdirectory: the tools and tests are then off unless asked for).
cmake_minimum_required(VERSION 3.20)
project(hublab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HUBLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HUBLAB_BUILD_TESTS "Build the Catch2 suites" ${PROJECT_IS_TOP_LEVEL})
option(HUBLAB_BUILD_TOOLS "Build the hublab program and benchmarks (native) or the wasm module (Emscripten)" ${PROJECT_IS_TOP_LEVEL})
option(HUBLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(HUBLAB_WASM_SIMD "Emscripten: compile with wasm SIMD (off: the module for browsers without it)" ON)
option(HUBLAB_INSTALL "Generate the install rules (headers, library, hublabConfig.cmake)" ${PROJECT_IS_TOP_LEVEL})

include(cmake/Dependencies.cmake)

if(HUBLAB_SANITIZE OR HUBLAB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HUBLAB_FUZZ)
  # Every object is instrumented for coverage; only the targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(EMSCRIPTEN)
  # C++ exceptions must be enabled at compile and link time, or catch never
  # catches. WebAssembly's own exception handling (-fwasm-exceptions), not
  # Emscripten's JS emulation (-fexceptions): the emulation routes every call
  # that may throw past a destructor through a JS trampoline, which made the
  # planner's loops run at half the native speed. Chromium >= 95 and node >= 17
  # support it.
  add_compile_options(-fwasm-exceptions)
  # wasm SIMD lets clang vectorise element-wise loops as g++ does natively;
  # it reorders no floating-point sum, so results stay bit-identical (tested
  # by tests/wasm/native_equals_wasm.test.mjs). The explorer also ships a
  # module without it (HUBLAB_WASM_SIMD=OFF, scripts/build.sh wasm-nosimd)
  # for browsers that lack SIMD; the page picks one by feature detection.
  if(HUBLAB_WASM_SIMD)
    add_compile_options(-msimd128)
  endif()
  # Two post-MVP features every browser with wasm exceptions has: saturating
  # float-to-int conversions (clang otherwise guards each cast with range
  # checks and branches) and bulk memory (memcpy and memset as one
  # memory.copy / memory.fill instead of a loop in the module). Neither
  # changes a result that is defined; together 2-5% off the planners' time
  # (docs/PERFORMANCE.md, "WebAssembly against native").
  add_compile_options(-mnontrapping-fptoint -mbulk-memory)
  add_link_options(-fwasm-exceptions -sALLOW_MEMORY_GROWTH=1 -sASSERTIONS=0 -mnontrapping-fptoint -mbulk-memory)
else()
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()

add_subdirectory(core)
if(HUBLAB_BUILD_TOOLS)
  if(EMSCRIPTEN)
    add_subdirectory(wasm)
  else()
    add_subdirectory(native)
  endif()
endif()
if(HUBLAB_INSTALL)
  include(cmake/Install.cmake)
endif()
if(HUBLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HUBLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
