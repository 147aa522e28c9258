// The simulated world of one episode: a HUB whose true state is known, driven
// one action at a time with its own random stream.
#pragma once

#include "model/hub_model.h"
#include "random/rng.h"

namespace hublab {

struct StepOutcome {
  Observation observation;
  // What the step earned: the drawn item's utility for an arm pull (hidden
  // from the agent), minus the answering teacher's cost for a query.
  double reward = 0.0;
  // The expectation the paper's figures plot: the arm's expected utility
  // dot(u, d_k) for a pull, minus the cost for a query.
  double expected_reward = 0.0;
};

class Environment {
 public:
  Environment(const HubModel& model, HubState truth, std::uint64_t seed)
      : model_(model), truth_(std::move(truth)), rng_(seed) {}

  // Takes `action`; throws ScenarioError if it is out of range.
  StepOutcome step(int action);

  const HubState& truth() const { return truth_; }
  const HubModel& model() const { return model_; }

 private:
  const HubModel& model_;
  HubState truth_;
  Rng rng_;
};

}  // namespace hublab
