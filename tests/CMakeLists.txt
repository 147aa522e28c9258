# The Catch2 suites mirror the source tree (tests/belief tests core/belief, ...)
# and share one test main. The same core suite builds natively and, under
# Emscripten, as wasm that ctest runs under node; native/ has its own
# command-line tests.
add_library(hublab_test_main OBJECT test_main.cpp)
target_link_libraries(hublab_test_main PUBLIC hublab_vendor)

add_executable(hublab_core_tests
  support/small_scenarios.cpp
  random/cumulative_draw_test.cpp
  random/guided_cumulative_test.cpp
  random/rng_test.cpp
  scenario/grid_test.cpp
  scenario/scenario_test.cpp
  scenario/scenario_json_test.cpp
  scenario/presets_test.cpp
  model/answer_table_test.cpp
  model/hub_model_test.cpp
  estimation/rationality_test.cpp
  estimation/query_bounds_test.cpp
  belief/product_belief_test.cpp
  belief/calibration_test.cpp
  belief/history_posteriors_test.cpp
  belief/particle_belief_test.cpp
  policy/naive_test.cpp
  policy/oracle_test.cpp
  registry/policy_registry_test.cpp
  experiment/summary_test.cpp
  experiment/rationality_study_test.cpp
  experiment/episode_test.cpp
  experiment/long_episodes_test.cpp
  scenario/strict_json_test.cpp
  planner/pomcpow_test.cpp
  planner/leaf_estimators_test.cpp
  planner/search_arena_test.cpp
  planner/weighted_particles_test.cpp
  ats/ats_test.cpp
  ats/estimate_then_plan_test.cpp
  api/episode_session_test.cpp
)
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
endif()
if(NOT EMSCRIPTEN AND NOT HUBLAB_SANITIZE)
  # Peak RSS means nothing under the sanitizers' shadow memory.
  add_test(NAME "native: memory estimate against peak RSS"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/memory_estimate_test.sh $<TARGET_FILE:hublab>)
endif()
