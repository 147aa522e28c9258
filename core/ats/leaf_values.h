// How ATS values a new leaf of its search tree (the paper's Appendix B and ours).
//
//   random-action      roll out uniformly random actions for the remaining depth
//   random-arm         roll out uniformly random arm pulls
//   best-arm           roll out the arm that is best under the agent's belief at
//                      the leaf: the exact posterior of the leaf's history (the
//                      paper's text: "the highest expected utility according to
//                      the current belief")
//   best-arm-particle  roll out the best arm of the simulated particle itself:
//                      what the original code did, since its leaf belief held a
//                      single particle. The rollout then knows the state, so
//                      information is worth almost nothing inside the tree.
//   posterior          no rollout: the leaf is worth what exploiting its exact
//                      posterior earns for the rest of the episode,
//                      max_k E[u . d_k | history] * sum_{i < H} gamma^i, with H the
//                      steps left after the leaf. A query that can change the
//                      best arm raises this value; one that cannot (a beta = 0
//                      teacher) leaves it unchanged, so it is worth exactly its cost.
// Rollouts earn the particle's rewards for `depth_left` steps, discounted by the
// planning discount.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "ats/hub_planning_model.h"
#include "belief/history_posteriors.h"
#include "planner/leaf_estimator.h"

namespace hublab {

enum class LeafKind { RandomAction, RandomArm, BestArm, BestArmParticle, Posterior };

// "random-action" ... "posterior"; throws ScenarioError(field) for anything else.
LeafKind parse_leaf_kind(const std::string& text, const std::string& field);
bool needs_posteriors(LeafKind kind);

// What the estimator keeps in each observation node of the tree: the handle
// of the node's exact posterior in the HistoryPosteriors (-1 without
// posteriors) and the probability of the observation that created it.
struct HubNodeData {
  std::int32_t posterior = -1;
  double probability = 0.0;  // P(o | parent, a), with the pair's and the teacher's probability
};

class HubLeafEstimator : public planner::LeafEstimator<HubPlanningModel::State, HubPlanningModel::Observation, HubNodeData> {
 public:
  // `posteriors` may be null unless the kind needs them.
  HubLeafEstimator(HubPlanningModel& model, HistoryPosteriors* posteriors, LeafKind kind);

  // Before each search: the agent's belief, the depth simulations start with,
  // and the steps left in the episode (including the one being planned).
  void begin_search(const ProductBelief& belief, int planning_depth, int steps_left);
  // After each search: the belief may go away (the estimator keeps no pointer to it).
  void end_search() { belief_ = nullptr; }

  using Leaf = planner::Leaf<HubPlanningModel::Observation, HubNodeData>;
  double estimate(const HubPlanningModel::State& s, const Leaf& leaf, Rng& rng) override;
  void clear(HubNodeData& root) override;
  void compacted(std::span<HubNodeData> kept) override;
  // With exact_rewards, the tree's rewards are the expected rewards under each
  // node's exact posterior (needs posteriors).
  void set_exact_rewards(bool on);
  bool has_node_rewards() const override { return exact_rewards_; }
  double node_reward(const HubNodeData& node, int action) override;
  // Exact observation probabilities from the node posteriors (ExpectedBackup).
  bool has_observation_probabilities() const override { return posteriors_ != nullptr; }
  double observation_probability(const HubNodeData& node) override { return node.probability; }
  // Every observation of an action (expand_all_observations).
  bool enumerates_observations() const override { return posteriors_ != nullptr; }
  void observations(const HubNodeData& node, int action, std::vector<HubPlanningModel::Observation>& out) override;

 private:
  double geometric_sum(int steps) const;

  HubPlanningModel& model_;
  HistoryPosteriors* posteriors_;
  LeafKind kind_;
  const ProductBelief* belief_ = nullptr;  // only between begin_search and end_search
  int planning_depth_ = 0;
  int steps_left_ = 0;
  std::vector<Observation> scratch_;  // observations being enumerated
  bool exact_rewards_ = false;
  std::int32_t next_posterior_ = 0;  // the handle the next derived posterior gets
  std::vector<int> scratch_ids_;      // compacted(): old handle -> new
  std::vector<double> geometric_;    // geometric_[n] = sum_{i < n} gamma^i, for n up to the steps left
};

}  // namespace hublab
