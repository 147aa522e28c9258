// The HUB-POMDP in the form POMCPOW plans in (planner::GenerativePomdp).
//
// States never change in a HUB (T(s, a) = s), so a planning state is the id
// of a particle: a grid state drawn from the agent's exact belief, stored once
// with its arm values in a pool. Observations are small integer codes, unique
// below each action: an arm pull's code is the item; a query's is
// (teacher * pairs + pair) * 2 + label.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "belief/product_belief.h"
#include "model/hub_model.h"
#include "planner/pomdp_model.h"
#include "random/cumulative_draw.h"
#include "random/guided_cumulative.h"

namespace hublab {

class HubPlanningModel {
 public:
  using State = std::uint32_t;
  using Observation = std::int32_t;

  // Arm values and answer probabilities are tabulated per utility vector up to this many entries per table.
  static constexpr double kTableLimit = 1 << 20;

  // `planning_discount` is the gamma used inside the tree (1 for the paper's
  // "finite" variant); tables of more than `table_limit` entries are not
  // built, their entries computed when needed (the same bits: tests compare
  // the two). Keeps a reference to `model`.
  HubPlanningModel(const HubModel& model, double planning_discount, double table_limit = kTableLimit);

  int num_actions() const { return num_actions_; }
  double discount() const { return discount_; }
  bool is_terminal(State) const { return false; }
  planner::Transition<State, Observation> generate(State s, int action, Rng& rng) const;
  // Z(o | s, a, s') without the state-independent factors (pair and teacher probabilities).
  double observation_weight(State s, int action, State next, Observation o) const;

  // The particle pool. Draws a state from `belief` (through precomputed
  // cumulative weights: call set_root_belief first) and stores it.
  void set_root_belief(const ProductBelief& belief);
  State sample_particle(Rng& rng);
  // Stores a given state (a utility vector and one distribution per arm, grid indices): a root
  // particle drawn from another belief (ATS's belief=particles).
  State add_particle(std::uint32_t utility, const std::uint32_t* arms);
  void clear_particles();
  // The bytes the model takes with `particles` root samples in its pool, from
  // the grid's counts alone (for sizing a run before it starts).
  static double memory_bytes(const GridCounts& grid, double particles);
  std::size_t num_particles() const { return utility_.size(); }

  double arm_value(State s, int arm) const { return values_[s * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(arm)]; }
  int best_arm(State s) const { return best_[s]; }
  HubState state(State s) const;

  // Observation codes and back.
  Observation encode(const hublab::Observation& o) const;
  hublab::Observation decode(int action, Observation code) const;

  const HubModel& hub() const { return model_; }

 private:
  // P(query observation `code` | utility vector v): tabulated, or computed when the table would be large.
  double answer_likelihood(std::size_t v, Observation code) const;
  double compute_answer_likelihood(std::size_t v, Observation code) const;
  std::size_t sample_cdf(const std::vector<double>& cdf, std::size_t begin, std::size_t size, Rng& rng) const;
  bool is_arm(int action) const { return action < arms_; }
  std::vector<std::uint32_t> scratch_arms_;  // sample_particle's draws

  const HubModel& model_;
  double discount_;
  // The HUB's sizes and step tables, held here so that the hot paths below
  // read them in one load, not through the model, its scenario and its grid.
  int arms_, items_, pairs_, teachers_, num_actions_;
  std::size_t distributions_;  // candidate distributions per arm
  bool general_;  // Selection::General: the query action's teacher is drawn
  bool chooses_pairs_;  // QueryChoice::Agent: the query action names its pair
  std::vector<double> query_reward_;      // per teacher: minus its cost
  std::vector<double> item_probability_;  // [distribution][item]
  std::vector<double> pair_cdf_;
  // Particle pool: utility index, arm distribution indices, arm values, best arm.
  std::vector<std::uint32_t> utility_;
  std::vector<std::uint32_t> arm_dist_;
  std::vector<double> values_;
  std::vector<int> best_;
  // The root belief's factors as guided tables: the utility weights, then each arm's.
  GuidedCumulative root_utility_;
  std::vector<GuidedCumulative> root_arms_;
  std::vector<double> dist_cdf_;  // per candidate distribution, cumulative over items
  std::vector<double> value_table_;  // [utility vector][distribution]: dot(u, d)
  // [utility vector][query observation code]: the model's answer table
  // (model/answer_table.h) laid out per hypothesis, so that a particle's
  // answer probabilities are adjacent: the same numbers, one load each.
  std::vector<double> answer_table_;
  std::size_t codes_ = 0;  // query observation codes: teachers x pairs x 2
};

// The hot paths of planning, inline so that the planner's loop can fold them in.

inline std::size_t HubPlanningModel::sample_cdf(const std::vector<double>& cdf, std::size_t begin, std::size_t size, Rng& rng) const {
  return draw_cumulative(cdf.data() + begin, size, rng);
}

inline planner::Transition<HubPlanningModel::State, HubPlanningModel::Observation> HubPlanningModel::generate(State s, int action, Rng& rng) const {
  if (is_arm(action)) {
    const std::size_t dist = arm_dist_[s * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(action)];
    const auto item = sample_cdf(dist_cdf_, dist * static_cast<std::size_t>(items_), static_cast<std::size_t>(items_), rng);
    return {s, static_cast<Observation>(item), arm_value(s, action)};
  }
  // Under query_choice "agent" the action names the pair (and, specific, the teacher) as HubModel lays them out.
  const int query = action - arms_;
  const int teacher = general_ ? static_cast<int>(rng.below(static_cast<std::uint64_t>(teachers_))) : chooses_pairs_ ? query / pairs_ : query;
  const auto pair = chooses_pairs_ ? query % pairs_ : static_cast<int>(sample_cdf(pair_cdf_, 0, pair_cdf_.size(), rng));
  const Observation prefer_second = (teacher * pairs_ + pair) * 2 + 1;
  const int label = rng.bernoulli(answer_likelihood(utility_[s], prefer_second)) ? 1 : 0;
  return {s, prefer_second - 1 + label, query_reward_[static_cast<std::size_t>(teacher)]};
}

inline double HubPlanningModel::observation_weight(State, int action, State next, Observation o) const {
  if (is_arm(action))
    return item_probability_[arm_dist_[next * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(action)] * static_cast<std::size_t>(items_) +
                             static_cast<std::size_t>(o)];
  return answer_likelihood(utility_[next], o);
}

inline double HubPlanningModel::answer_likelihood(std::size_t v, Observation code) const {
  if (answer_table_.empty()) return compute_answer_likelihood(v, code);
  return answer_table_[v * codes_ + static_cast<std::size_t>(code)];
}

}  // namespace hublab
