# The WebAssembly module: core/ with its Embind bindings, as one ES6 module
# (hublab-core.mjs + hublab-core.wasm) that a page, a module Worker and node
# all load, plus the thin JS wrapper (hublab.mjs) copied beside it.
add_executable(hublab_wasm bindings.cpp)
# The bindings run once per call from JS: compiled for size, as core's cold code is (core/CMakeLists.txt).
set_source_files_properties(bindings.cpp PROPERTIES COMPILE_OPTIONS -Os)
target_link_libraries(hublab_wasm PRIVATE hublab_core)
set_target_properties(hublab_wasm PROPERTIES OUTPUT_NAME "hublab-core" SUFFIX ".mjs")
target_link_options(hublab_wasm PRIVATE
  --bind
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createHublabCore
  # node is left out on purpose: with EXPORT_ES6 it is broken in 3.1.6 (see
  # TOOLCHAIN.md); node loads the module as a worker would, given the binary.
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1 -sFILESYSTEM=0)
# node, to write the series' typings from the module just linked.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(hublab_node ${CMAKE_CROSSCOMPILING_EMULATOR})
else()
  find_program(hublab_node node REQUIRED)
endif()
add_custom_command(TARGET hublab_wasm POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hublab.mjs ${CMAKE_CURRENT_SOURCE_DIR}/hublab.d.ts
          ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND ${hublab_node} ${CMAKE_CURRENT_SOURCE_DIR}/write-series-types.mjs ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Copying the JS wrapper and its types beside the module; the series' types from the series table")
