# The native side: the `hublab` command-line program (I/O, threads, clocks
# live here, not in core/) and its benchmarks.
# The self-contained report.html that `hublab experiment` writes is the web
# report page with its scripts inlined, uPlot included (from web/node_modules:
# scripts/setup.sh runs npm ci). Without web/node_modules (a native-only
# install, a cluster node without npm) the CLI is built all the same and writes
# no report.html, saying why where its path would be printed.
set(HUBLAB_WEB_DIR "${PROJECT_SOURCE_DIR}/web")
set(report_sources "${HUBLAB_WEB_DIR}/src/report.html" "${HUBLAB_WEB_DIR}/src/report.js" "${HUBLAB_WEB_DIR}/src/explorer.css"
  "${HUBLAB_WEB_DIR}/src/page.css" "${HUBLAB_WEB_DIR}/node_modules/uplot/dist/uPlot.iife.min.js" "${HUBLAB_WEB_DIR}/node_modules/uplot/dist/uPlot.min.css")
set(HUBLAB_REPORT ON)
foreach(f ${report_sources})
  if(NOT EXISTS "${f}")
    set(HUBLAB_REPORT OFF)
    set(report_missing "${f}")
  endif()
endforeach()
if(HUBLAB_REPORT)
  set(report_depends ${report_sources})
else()
  message(WARNING "hublab: ${report_missing} is missing: the CLI will write no report.html (run scripts/setup.sh, which runs npm ci in web/, then configure again)")
  set(report_depends "")
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_template.cpp
  COMMAND ${CMAKE_COMMAND} -DWEB=${HUBLAB_WEB_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/report_template.cpp -DREPORT=${HUBLAB_REPORT}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedReport.cmake
  DEPENDS ${report_depends} ${PROJECT_SOURCE_DIR}/cmake/EmbedReport.cmake
  COMMENT "Inlining the report page into report_template.cpp")

add_library(hublab_native STATIC
  cli/scenario_source.cpp
  runner/output_file.cpp
  runner/checked_paths.cpp
  cli/validators.cpp
  cli/list_commands.cpp
  cli/episode_request.cpp
  cli/run_command.cpp
  cli/bench_command.cpp
  cli/experiment_commands.cpp
  cli/experiment_folder.cpp
  cli/sweep_commands.cpp
  cli/study_commands.cpp
  cli/report_file.cpp
  runner/results_file.cpp
  runner/results_lock.cpp
  runner/progress.cpp
  runner/parallel_episodes.cpp
  runner/thread_parallel_for.cpp
  runner/interrupt.cpp
  runner/experiment_run.cpp
  report/paper_reference.cpp
  report/table.cpp
  report/summary_table.cpp
  report/sweep_report.cpp
  report/study_tables.cpp
  report/teacher_study.cpp
  report/covid_study_report.cpp
  report/report_html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/report_template.cpp
)
target_include_directories(hublab_native PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hublab_native PUBLIC hublab_core CLI11::CLI11 Threads::Threads)

add_executable(hublab main.cpp)
target_link_libraries(hublab PRIVATE hublab_native)

if(benchmark_FOUND)
  add_executable(hublab_bench bench/bench_main.cpp)
  target_link_libraries(hublab_bench PRIVATE hublab_core benchmark::benchmark)
endif()
