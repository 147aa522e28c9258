// Stock leaf estimators for any model (planner::GenerativePomdp), so that a
// new model plans without writing one:
//   ZeroLeaf             every new leaf is worth 0 (a finite-horizon search, or
//                        POMCPOW.jl's default when the tree itself does the work);
//   RandomRolloutLeaf    the discounted return of uniformly random actions from
//                        the leaf's state for the depth left (POMCP's rollout);
//   ValueFunctionLeaf    a value function of the leaf's state and depth left,
//                        given as any callable (a heuristic, a learned value).
// Each draws only from the planner's Rng, so a seeded planner stays reproducible.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>

#include "planner/leaf_estimator.h"
#include "planner/pomcpow_options.h"

namespace hublab::planner {

template <class Model>
class ZeroLeaf : public LeafEstimator<typename Model::State, typename Model::Observation> {
 public:
  double estimate(const typename Model::State&, const Leaf<typename Model::Observation>&, Rng&) override { return 0.0; }
};

template <class Model>
class RandomRolloutLeaf : public LeafEstimator<typename Model::State, typename Model::Observation> {
 public:
  // Keeps a reference to `model`, which must outlive the estimator. A rollout
  // stops at a terminal state, after `max_steps` steps, or when the leaf's
  // depth left runs out, whichever comes first.
  explicit RandomRolloutLeaf(const Model& model, int max_steps = std::numeric_limits<int>::max())
      : model_(model), max_steps_(max_steps) {}

  double estimate(const typename Model::State& s, const Leaf<typename Model::Observation>& leaf, Rng& rng) override {
    double total = 0.0, weight = 1.0;
    typename Model::State state = s;
    const int steps = std::min(leaf.depth_left, max_steps_);
    for (int t = 0; t < steps && !model_.is_terminal(state); ++t) {
      const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(model_.num_actions())));
      auto step = model_.generate(state, a, rng);
      total += weight * step.reward;
      weight *= model_.discount();
      state = std::move(step.next);
    }
    return total;
  }

 private:
  const Model& model_;
  int max_steps_;
};

template <class Model>
class ValueFunctionLeaf : public LeafEstimator<typename Model::State, typename Model::Observation> {
 public:
  // value(state, depth_left): what the leaf is worth.
  using Function = std::function<double(const typename Model::State&, int depth_left)>;
  explicit ValueFunctionLeaf(Function value) : value_(std::move(value)) {}

  double estimate(const typename Model::State& s, const Leaf<typename Model::Observation>& leaf, Rng&) override {
    return value_(s, leaf.depth_left);
  }

 private:
  Function value_;
};

// POMCP (Silver and Veness 2010) as POMCPOW settings: every action tried at a
// node from its first visit (no action widening), every new observation its
// own child (no observation widening; equal observations still share one),
// and POMCP's descent along the generated observation and
// state (follow_generated). Pair it with RandomRolloutLeaf for POMCP's rollouts.
// Plan with the sampled backup, Pomcpow's default (planner/backups.h).
// (A POMCP root belief is a particle set; here the root sampler gives it.)
inline PomcpowOptions pomcp_options(PomcpowOptions o = {}) {
  o.enable_action_pw = false;
  o.k_observation = std::numeric_limits<double>::infinity();
  o.alpha_observation = 0.0;  // k * N^0 = infinity, also at N = 0 (where infinity * 0^(1/2) would be NaN)
  o.check_repeat_obs = true;
  o.follow_generated = true;
  o.expand_all_observations = false;
  return o;
}

}  // namespace hublab::planner
