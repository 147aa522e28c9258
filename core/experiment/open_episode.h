// Opening an episode, the one way every front end does it: the CLI's `run`
// and `bench`, the session of the web page and the wasm module, and anything
// else that starts a single episode from what a user typed. It resolves the
// task and the step count by the same rules everywhere, checks the policy
// specification and the run's memory before anything is built, and hands back
// the episode with the model it shares.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "experiment/episode.h"
#include "scenario/validate.h"

namespace hublab {

// The largest run index an episode may have (the session's, the CLI's --run, a record's).
inline constexpr int kMaxRunIndex = 1'000'000'000;

struct EpisodeRequest {
  Scenario scenario;  // validated (scenario/scenario_source.h resolves one)
  // A task name or a 1-based state index; empty: the scenario's first task
  // (an error when it lists none).
  std::string task;
  std::string policy = "random";  // a policy specification, "naive:T=50,teacher=2"
  std::uint64_t seed = 1;         // the master seed: with the task and run it fixes the episode
  int run = 0;
  int steps = 0;  // 0: the scenario's
  ValidationLimits limits;  // the run's memory estimate must fit memory_bytes
  // Seconds since any fixed origin, for policies' time budgets; empty where
  // the front end has no clock.
  std::function<double()> clock;
  // How errors about the task name it: "--task" on the command line, "config.task" in a session.
  std::string task_field = "task";
};

struct OpenedEpisode {
  std::shared_ptr<const HubModel> model;
  std::unique_ptr<Episode> episode;
};

// Throws ScenarioError naming the field: an unknown task, a bad policy
// specification, a run that would not fit the memory limit.
OpenedEpisode open_episode(const EpisodeRequest& request);

}  // namespace hublab
