# The native side: the `hublab` command-line program (I/O, threads, clocks
# live here, not in core/) and its benchmarks.
add_library(hublab_native STATIC
  cli/scenario_source.cpp
  cli/output_file.cpp
  cli/list_commands.cpp
  cli/run_command.cpp
  cli/bench_command.cpp
  cli/experiment_commands.cpp
  runner/results_file.cpp
  runner/progress.cpp
  runner/parallel_episodes.cpp
  report/paper_reference.cpp
  report/summary_table.cpp
)
target_include_directories(hublab_native PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hublab_native PUBLIC hublab_core CLI11::CLI11 Threads::Threads)

add_executable(hublab main.cpp)
target_link_libraries(hublab PRIVATE hublab_native)

if(benchmark_FOUND)
  add_executable(hublab_bench bench/bench_main.cpp)
  target_link_libraries(hublab_bench PRIVATE hublab_core benchmark::benchmark)
endif()
