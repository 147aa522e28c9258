// The policy interface every algorithm implements (baselines here, ATS in ats/).
//
// An episode calls act() once per step with the exact posterior, then
// observe() with what the step revealed. A policy owns its random stream,
// seeded from the context: nothing else draws from it. inspect() shows what
// the policy thought when it chose its last action, without a downcast.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "belief/product_belief.h"
#include "model/hub_model.h"

namespace hublab {

// What a policy may know when it is built.
struct PolicyContext {
  const HubModel& model;   // the HUB-POMDP the policy acts in; outlives the policy
  std::uint64_t seed = 0;  // the seed of the policy's own random stream
  int run = 0;             // 0-based run index of the episode within its task
  int steps = 0;           // the episode's length (planners with a horizon read it)
  // The true state. Only reference policies read it, and say so: the oracle,
  // and naive's emulation of the original code's pooling bug.
  const HubState* truth = nullptr;
  // Seconds since any fixed origin, for wall-clock budgets; empty where the
  // front end has no clock (core/ itself never reads one).
  std::function<double()> clock;
};

// A policy's final estimates, for the L2 error figures.
struct Estimates {
  Eigen::VectorXd utility;     // one value per item
  Eigen::VectorXd arm_values;  // one expected utility per arm
};

// One action as the policy valued it at its last decision.
struct ActionInsight {
  int action = 0;
  double value = 0.0;  // planners: Q at the root; myopic: its one-step Q; naive: estimated arm value
  int visits = -1;     // planners: N at the root; -1 where the policy does not count visits
};

// What a policy thought when it chose its last action.
struct PolicyInsight {
  // "planner" (a search tree), "lookahead" (myopic, kg: each action's value),
  // "sampling" (ids: the probability of each action in the distribution it
  // drew from), "phase" (naive's explore then exploit), "fixed" (random,
  // thompson and oracle: nothing to show).
  std::string kind = "fixed";
  std::string summary;                 // one sentence in words, for people
  std::vector<ActionInsight> actions;  // the actions it valued (empty for "fixed")
  // Planners only: the actions along the most visited path from the root, the
  // simulations of the last search and the tree's size after it.
  std::vector<int> best_path;
  int tree_queries = 0;
  std::size_t observation_nodes = 0;
  std::size_t action_nodes = 0;
};

class Policy {
 public:
  virtual ~Policy() = default;
  // The action to take now, in [0, model.num_actions()).
  virtual int act(const ProductBelief& belief) = 0;
  // What the last action revealed (called after the belief was updated).
  virtual void observe(int /*action*/, const Observation& /*obs*/) {}
  // The policy's estimates of the utilities and arm values. By default the
  // posterior means.
  virtual Estimates estimates(const ProductBelief& belief) const;
  // What the policy thought at its last act() (before the first: what it will do).
  virtual PolicyInsight inspect() const = 0;
};

// Posterior-mean estimates of a belief.
Estimates posterior_mean_estimates(const ProductBelief& belief);

}  // namespace hublab
