// The HUB-POMDP in the form POMCPOW plans in (planner::GenerativePomdp).
//
// States never change in a HUB (T(s, a) = s), so a planning state is the id
// of a particle: a grid state drawn from the agent's exact belief, stored once
// with its arm values in a pool. Observations are small integer codes, unique
// below each action: an arm pull's code is the item; a query's is
// (teacher * pairs + pair) * 2 + label.
#pragma once

#include <cstdint>
#include <vector>

#include "belief/product_belief.h"
#include "model/hub_model.h"
#include "planner/pomcpow.h"

namespace hublab {

class HubPlanningModel {
 public:
  using State = std::uint32_t;
  using Observation = std::int32_t;

  // `planning_discount` is the gamma used inside the tree (1 for the paper's
  // "finite" variant). Keeps a reference to `model`.
  HubPlanningModel(const HubModel& model, double planning_discount);

  int num_actions() const { return model_.num_actions(); }
  double discount() const { return discount_; }
  bool is_terminal(State) const { return false; }
  planner::Transition<State, Observation> generate(State s, int action, Rng& rng) const;
  // Z(o | s, a, s') without the state-independent factors (pair and teacher probabilities).
  double observation_weight(State s, int action, State next, Observation o) const;

  // The particle pool. Draws a state from `belief` (through precomputed
  // cumulative weights: call set_root_belief first) and stores it.
  void set_root_belief(const ProductBelief& belief);
  State sample_particle(Rng& rng);
  void clear_particles();
  std::size_t num_particles() const { return utility_.size(); }

  double arm_value(State s, int arm) const { return values_[s * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(arm)]; }
  int best_arm(State s) const { return best_[s]; }
  HubState state(State s) const;

  // Observation codes and back.
  Observation encode(const hublab::Observation& o) const;
  hublab::Observation decode(int action, Observation code) const;

  const HubModel& hub() const { return model_; }

 private:
  std::size_t sample_cdf(const std::vector<double>& cdf, std::size_t begin, std::size_t size, Rng& rng) const;

  const HubModel& model_;
  double discount_;
  int arms_, items_, pairs_;
  std::vector<double> pair_cdf_;
  // Particle pool: utility index, arm distribution indices, arm values, best arm.
  std::vector<std::uint32_t> utility_;
  std::vector<std::uint32_t> arm_dist_;
  std::vector<double> values_;
  std::vector<int> best_;
  // Cumulative weights of the root belief's factors: utility, then each arm's.
  std::vector<double> root_utility_cdf_;
  std::vector<double> root_arm_cdf_;
  std::vector<double> dist_cdf_;  // per candidate distribution, cumulative over items
};

}  // namespace hublab
