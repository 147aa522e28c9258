# The hublab core: scenario, model, belief, policies, experiment. No threads,
# files, clocks or processes in here: it builds for WebAssembly unchanged.
add_library(hublab_core STATIC
  random/rng.cpp
  scenario/scenario.cpp
  scenario/grid.cpp
  scenario/validate.cpp
  scenario/scenario_json.cpp
  scenario/presets.cpp
  scenario/task_select.cpp
  model/hub_model.cpp
  model/environment.cpp
  belief/product_belief.cpp
  belief/belief_summary.cpp
  belief/history_posteriors.cpp
  policy/policy.cpp
  policy/policy_options.cpp
  policy/baselines.cpp
  policy/naive.cpp
  policy/myopic.cpp
  ats/hub_planning_model.cpp
  ats/leaf_values.cpp
  ats/ats_policy.cpp
  registry/policy_registry.cpp
  experiment/episode.cpp
  experiment/trace.cpp
  experiment/suites.cpp
  experiment/summary.cpp
  experiment/plan.cpp
  api/session_config.cpp
  api/episode_session.cpp
  api/catalog.cpp
)
target_include_directories(hublab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hublab_core PUBLIC Eigen3::Eigen hublab_vendor)
target_compile_features(hublab_core PUBLIC cxx_std_20)
# Same seed, same trace natively and in wasm needs the same floating-point
# results, hence the same order of operations. Eigen's SSE2 kernels sum in a
# different order than its scalar code, which is all Emscripten can compile
# here (Eigen 3.4's SSE headers hold x86 inline assembly), and rounding
# differences do flip near-tied decisions (the ATS best-arm rollout). So Eigen
# runs scalar everywhere: PUBLIC, because code that includes Eigen must agree
# with the library on it. The cost is measured in docs/PERFORMANCE.md.
target_compile_definitions(hublab_core PUBLIC EIGEN_DONT_VECTORIZE)
