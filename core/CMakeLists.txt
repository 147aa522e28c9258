# The hublab core: scenario, model, belief, policies, experiment. No threads,
# files, clocks or processes in here: it builds for WebAssembly unchanged.
add_library(hublab_core STATIC
  random/mt19937_64.cpp
  random/rng.cpp
  scenario/scenario.cpp
  scenario/grid.cpp
  scenario/validate.cpp
  scenario/scenario_json.cpp
  scenario/strict_json.cpp
  scenario/scenario_error.cpp
  scenario/presets.cpp
  scenario/task_select.cpp
  scenario/scenario_source.cpp
  model/answer_table.cpp
  model/hub_model.cpp
  model/environment.cpp
  estimation/rationality.cpp
  estimation/query_bounds.cpp
  belief/product_belief.cpp
  belief/belief_summary.cpp
  belief/history_posteriors.cpp
  belief/particle_belief.cpp
  policy/policy.cpp
  policy/policy_options.cpp
  policy/baselines.cpp
  policy/naive.cpp
  policy/myopic.cpp
  ats/hub_planning_model.cpp
  ats/leaf_values.cpp
  ats/ats_search_sampled.cpp
  ats/ats_search_expected.cpp
  ats/ats_policy.cpp
  ats/estimate_then_plan.cpp
  registry/policy_registry.cpp
  experiment/episode.cpp
  experiment/open_episode.cpp
  experiment/series.cpp
  experiment/trace.cpp
  experiment/suites.cpp
  experiment/metrics.cpp
  experiment/summary.cpp
  experiment/checked_json.cpp
  experiment/record_json.cpp
  experiment/plan.cpp
  experiment/run_memory.cpp
  experiment/rationality_study.cpp
  api/session_config.cpp
  api/episode_session.cpp
  api/catalog.cpp
)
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
# Same seed, same trace natively and in wasm needs the same floating-point
# results, hence the same order of operations. Eigen's SSE2 kernels sum in a
# different order than its scalar code, which is all Emscripten can compile
# here (Eigen 3.4's SSE headers hold x86 inline assembly), and rounding
# differences do flip near-tied decisions (the ATS best-arm rollout). So Eigen
# runs scalar everywhere: PUBLIC, because code that includes Eigen must agree
# with the library on it. The cost is measured in docs/PERFORMANCE.md.
target_compile_definitions(hublab_core PUBLIC EIGEN_DONT_VECTORIZE)
