// hublab run SCENARIO: one episode with its per-step trace.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "runner/output_file.h"
#include "cli/episode_request.h"
#include "cli/validators.h"
#include "experiment/open_episode.h"
#include "experiment/trace.h"
#include "runner/parallel_episodes.h"

namespace hublab::cli {
namespace {

struct RunArgs {
  EpisodeArgs episode;
  std::string format = "csv";
  std::string out;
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
  const SeriesLayout layout(*opened.model);
  if (csv) out << trace_csv_header(layout) << "\n";
  std::vector<double> row;
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    layout.fill(episode, &s, row);
    out << (csv ? trace_csv_row(layout, s.t, row) : trace_step_json(layout, s.t, row).dump()) << "\n";
  }
  const EpisodeRecord rec = episode.record();
  if (file) file->commit();
  std::cerr << "task " << rec.task << ", " << episode.steps() << " steps: sampled return " << rec.sampled_undiscounted
            << " (discounted " << rec.sampled_discounted << ")\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  static RunArgs args;
  auto* cmd = app.add_subcommand("run", "Run one episode and write its per-step trace");
  cmd->add_option("scenario", args.episode.scenario, "Preset name or scenario file")->required();
  cmd->add_option("-p,--policy", args.episode.policy, "Policy specification, e.g. naive:T=50,teacher=2")->capture_default_str();
  cmd->add_option("-t,--task", args.episode.task, "Task name or 1-based state index (default: the scenario's first task)");
  cmd->add_option("-s,--seed", args.episode.seed, "Master seed")->capture_default_str()->check(seed_up_to());
  cmd->add_option("--run", args.episode.run, "Run index (with the seed and task it fixes the episode)")->capture_default_str()->check(integer_in(0, INT32_MAX));
  cmd->add_option("-n,--steps", args.episode.steps, "Steps (default: the scenario's)")->check(CLI::Range(1, 10'000'000));
  cmd->add_option("-f,--format", args.format, "Trace format")->capture_default_str()->check(CLI::IsMember({"csv", "jsonl"}));
  cmd->add_option("-o,--out", args.out, "Trace file (default: standard output)");
  add_memory_limit_option(*cmd, args.episode.memory_limit);
  cmd->callback([&action] { action = [] { return run(args); }; });
}

}  // namespace hublab::cli
