// One episode: a policy acting in a simulated world for a number of steps,
// with the exact belief updated after every step.
//
// Seeds: the master seed, the task's name and the run index fix the episode.
// The world and the policy draw from separate streams, so the same (seed,
// task, run) gives every policy the same world randomness wherever their
// actions agree, whatever else runs in the same process or job.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "belief/product_belief.h"
#include "model/environment.h"
#include "policy/registry.h"

namespace hublab {

enum class Stream : std::uint64_t { World = 0, Policy = 1 };

// The seed of one stream of the episode (seed, task, run).
std::uint64_t episode_seed(std::uint64_t master_seed, const std::string& task, int run, Stream stream);

// The outcome of one episode, as stored in an experiment's results file.
struct EpisodeRecord {
  std::string policy;  // the policy's label (its specification)
  std::string task;    // the task's name
  int run = 0;         // 0-based
  // One code per step: k for a pull of arm k, K + m for a query answered by
  // teacher m. Rewards, best-arm and query frequencies derive from these.
  std::vector<int> codes;
  double sampled_discounted = 0.0;    // sum_t gamma^t * (drawn item utility or -cost)
  double sampled_undiscounted = 0.0;  // the same without discount
  std::vector<double> utility_estimate;    // the policy's final estimates
  std::vector<double> arm_value_estimate;
};

// What one step did, for traces. `belief` is the posterior after the step.
struct StepTrace {
  int t = 0;  // 1-based
  int action = 0;
  Observation observation;
  double reward = 0.0;
  double expected_reward = 0.0;
  const ProductBelief* belief = nullptr;
};

// The code of a step (see EpisodeRecord::codes).
int step_code(const HubModel& model, int action, const Observation& obs);

// Runs one episode of `steps` steps. `model` must use the factory's selection
// mode. `on_step`, if set, sees every step; `clock` (seconds), if set, is
// handed to the policy for wall-clock budgets.
EpisodeRecord run_episode(const PolicyFactory& factory, const HubModel& model, const Task& task, std::uint64_t master_seed,
                          int run, int steps, const std::function<void(const StepTrace&)>& on_step = {},
                          const std::function<double()>& clock = {});

}  // namespace hublab
