#include "cli/episode_request.h"

#include "cli/scenario_source.h"
#include "cli/validators.h"

namespace hublab::cli {

EpisodeRequest episode_request(const EpisodeArgs& a) {
  EpisodeRequest r;
  r.limits = limits_from(a.memory_limit);
  r.scenario = load_scenario(a.scenario, r.limits);
  r.task = a.task;
  r.task_field = "--task";
  r.policy = a.policy;
  r.seed = a.seed;
  r.run = a.run;
  r.steps = a.steps;
  return r;
}

void add_summary_jobs_option(CLI::App& cmd, int& jobs) {
  cmd.add_option("-j,--jobs", jobs, "Threads for each step's belief summary (default: all cores; the same numbers on any count)")
      ->transform(integer_in(1, 4096));
}

void add_episode_options(CLI::App& cmd, EpisodeArgs& a, bool scenario_required, bool with_run, const std::string& steps_help) {
  auto* scenario = cmd.add_option("scenario", a.scenario, "Preset name or scenario file");
  if (scenario_required) scenario->required();
  else scenario->capture_default_str();
  cmd.add_option("-p,--policy", a.policy, "Policy specification, e.g. naive:T=50,teacher=2")->capture_default_str();
  cmd.add_option("-t,--task", a.task, "Task name, 1-based state index, or prior:1 (a state drawn from the prior with the seed; default: the scenario's first task)")->capture_default_str();
  cmd.add_option("-s,--seed", a.seed, "Master seed")->capture_default_str()->transform(seed_up_to());
  if (with_run)
    cmd.add_option("--run", a.run, "Run index (with the seed and task it fixes the episode)")->capture_default_str()->transform(integer_in(0, kMaxRunIndex));
  auto* steps = cmd.add_option("-n,--steps", a.steps, steps_help)->transform(integer_in(1, ValidationLimits::kMaxSteps));
  if (a.steps > 0) steps->capture_default_str();
  add_memory_limit_option(cmd, a.memory_limit);
}

}  // namespace hublab::cli
