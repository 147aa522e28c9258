# The hublab core: scenario, model, belief, policies, experiment. No threads,
# files, clocks or processes in here: it builds for WebAssembly unchanged.
# Every source file of core/: a new file (a policy, a model) needs no line here.
file(GLOB_RECURSE hublab_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hublab_core STATIC ${hublab_core_sources})
configure_file(api/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/api/version.h @ONLY)
add_library(hublab::core ALIAS hublab_core)
set_target_properties(hublab_core PROPERTIES EXPORT_NAME core OUTPUT_NAME hublab)
# Headers are included by their folder ("belief/product_belief.h"); installed
# they live under include/hublab, which is on the path too, so a user may
# write <hublab/api/episode_session.h> or the umbrella <hublab/hublab.h>. In a
# build tree (add_subdirectory, FetchContent) a link include/hublab -> core/
# gives the same spelling.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include/hublab SYMBOLIC)
target_include_directories(hublab_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                                              $<INSTALL_INTERFACE:include/hublab> $<INSTALL_INTERFACE:include>)
target_link_libraries(hublab_core PUBLIC Eigen3::Eigen)
if(EMSCRIPTEN)
  target_link_libraries(hublab_core PUBLIC $<BUILD_INTERFACE:hublab_vendor>)
else()
  target_link_libraries(hublab_core PUBLIC nlohmann_json::nlohmann_json)
endif()
target_compile_features(hublab_core PUBLIC cxx_std_20)
# The page downloads the module: the code that runs once per episode or per
# request (scenario parsing and validation, the session's JSON, experiment
# bookkeeping) is compiled for size there, the planners and beliefs for speed.
# -Os keeps IEEE semantics (and wasm has no fused multiply-add), so traces
# stay identical (tests/wasm/native_equals_wasm.test.mjs).
if(EMSCRIPTEN)
  file(GLOB_RECURSE hublab_core_cold_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/experiment/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/registry/*.cpp)
  set_source_files_properties(${hublab_core_cold_sources} PROPERTIES COMPILE_OPTIONS -Os)
endif()
# Same seed, same trace natively and in wasm needs the same floating-point
# results, hence the same order of operations. Eigen's SSE2 kernels sum in a
# different order than its scalar code, which is all Emscripten can compile
# here (Eigen 3.4's SSE headers hold x86 inline assembly), and rounding
# differences do flip near-tied decisions (the ATS best-arm rollout). So Eigen
# runs scalar everywhere: PUBLIC, because code that includes Eigen must agree
# with the library on it. The cost is measured in docs/PERFORMANCE.md.
target_compile_definitions(hublab_core PUBLIC EIGEN_DONT_VECTORIZE)
