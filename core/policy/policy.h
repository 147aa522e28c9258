// The policy interface every algorithm implements (baselines here, ATS next).
//
// An episode calls act() once per step with the exact posterior, then
// observe() with what the step revealed. A policy owns its random stream,
// seeded from the context: nothing else draws from it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>

#include "belief/product_belief.h"
#include "model/hub_model.h"

namespace hublab {

// What a policy may know when it is built.
struct PolicyContext {
  const HubModel& model;   // the HUB-POMDP the policy acts in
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
};

// Posterior-mean estimates of a belief.
Estimates posterior_mean_estimates(const ProductBelief& belief);

}  // namespace hublab
