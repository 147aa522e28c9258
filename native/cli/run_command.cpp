// hublab run SCENARIO: one episode with its per-step trace.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "runner/output_file.h"
#include "cli/episode_request.h"
#include "experiment/open_episode.h"
#include "experiment/trace.h"
#include "runner/parallel_episodes.h"
#include "runner/thread_parallel_for.h"

namespace hublab::cli {
namespace {

struct RunArgs {
  EpisodeArgs episode;
  std::string format = "csv";
  std::string out;
  int jobs = 0;  // 0: all cores
};

int run(const RunArgs& a) {
  EpisodeRequest request = episode_request(a.episode);
  request.clock = steady_seconds;
  const OpenedEpisode opened = open_episode(request);
  Episode& episode = *opened.episode;

  std::unique_ptr<AtomicOutputFile> file;
  if (!a.out.empty()) file = std::make_unique<AtomicOutputFile>(a.out);
  std::ostream& out = file ? file->stream() : std::cout;
  const bool csv = a.format == "csv";
  SeriesLayout layout(*opened.model);
  layout.set_parallel(thread_parallel_for(a.jobs > 0 ? a.jobs : machine_threads()));
  if (csv) out << trace_csv_header(layout) << "\n";
  std::vector<double> row;
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    layout.fill(episode, &s, row);
    out << (csv ? trace_csv_row(layout, s.t, row) : trace_step_json(layout, s.t, row).dump()) << "\n";
  }
  const EpisodeRecord rec = episode.record();
  if (file) file->commit();
  // The names of the metrics (experiment/metrics.cpp), as the explorer's scoreboard and the reports use them:
  // the discounted return counts each step's expected reward, the sampled one what the drawn item earned.
  std::cerr << "task " << rec.task << ", " << episode.steps() << " steps: discounted return " << episode.discounted_expected_return()
            << " (expected rewards); sampled return " << rec.sampled_undiscounted << " (discounted " << rec.sampled_discounted << ")\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  static RunArgs args;
  auto* cmd = app.add_subcommand("run", "Run one episode and write its per-step trace");
  add_episode_options(*cmd, args.episode, true, true, "Steps (default: the scenario's)");
  cmd->add_option("-f,--format", args.format, "Trace format")->capture_default_str()->check(CLI::IsMember({"csv", "jsonl"}));
  cmd->add_option("-o,--out", args.out, "Trace file (default: standard output)");
  add_summary_jobs_option(*cmd, args.jobs);
  cmd->callback([&action] { action = [] { return run(args); }; });
}

}  // namespace hublab::cli
