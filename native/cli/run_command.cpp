// hublab run SCENARIO: one episode with its per-step trace.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "experiment/episode.h"
#include "experiment/run_memory.h"
#include "experiment/trace.h"
#include "registry/policy_registry.h"
#include "runner/parallel_episodes.h"
#include "scenario/scenario_error.h"
#include "scenario/task_select.h"

namespace hublab::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string policy = "random";
  std::string task;
  std::uint64_t seed = 1;
  int steps = 0;
  int run = 0;
  std::string format = "csv";
  std::string out;
  double memory_limit = 4096;
};

int run(const RunArgs& a) {
  const Scenario sc = load_scenario(a.scenario, limits_from(a.memory_limit));
  const PolicyFactory factory(parse_policy_spec(a.policy), sc);
  if (a.task.empty() && sc.tasks.empty())
    throw ScenarioError("--task", "the scenario lists no tasks: give a state index with --task");
  const Task task = a.task.empty() ? sc.tasks.front() : select_tasks(sc, {a.task}).front();
  const int steps = a.steps > 0 ? a.steps : sc.steps;
  check_run_memory(sc, {&factory}, steps, 1, 0, limits_from(a.memory_limit));
  const auto model = std::make_shared<const HubModel>(sc, factory.selection());

  std::unique_ptr<AtomicOutputFile> file;
  if (!a.out.empty()) file = std::make_unique<AtomicOutputFile>(a.out);
  std::ostream& out = file ? file->stream() : std::cout;
  const bool csv = a.format == "csv";
  if (csv) out << trace_csv_header(*model) << "\n";
  Episode episode(model, factory, task, a.seed, a.run, steps, steady_seconds);
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    const BeliefSummary b = summarize_belief(episode.belief());
    out << (csv ? trace_csv_row(*model, s, b) : step_to_json(*model, s, b).dump()) << "\n";
  }
  const EpisodeRecord rec = episode.record();
  if (file) file->commit();
  std::cerr << "task " << rec.task << ", " << steps << " steps: sampled return " << rec.sampled_undiscounted
            << " (discounted " << rec.sampled_discounted << ")\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  static RunArgs args;
  auto* cmd = app.add_subcommand("run", "Run one episode and write its per-step trace");
  cmd->add_option("scenario", args.scenario, "Preset name or scenario file")->required();
  cmd->add_option("-p,--policy", args.policy, "Policy specification, e.g. naive:T=50,teacher=2")->capture_default_str();
  cmd->add_option("-t,--task", args.task, "Task name or 1-based state index (default: the scenario's first task)");
  cmd->add_option("-s,--seed", args.seed, "Master seed")->capture_default_str()->check(seed_up_to());
  cmd->add_option("--run", args.run, "Run index (with the seed and task it fixes the episode)")->capture_default_str()->check(integer_in(0, INT32_MAX));
  cmd->add_option("-n,--steps", args.steps, "Steps (default: the scenario's)")->check(CLI::Range(1, 10'000'000));
  cmd->add_option("-f,--format", args.format, "Trace format")->capture_default_str()->check(CLI::IsMember({"csv", "jsonl"}));
  cmd->add_option("-o,--out", args.out, "Trace file (default: standard output)");
  add_memory_limit_option(*cmd, args.memory_limit);
  cmd->callback([&action] { action = [] { return run(args); }; });
}

}  // namespace hublab::cli
