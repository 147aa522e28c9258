#include "ats/leaf_values.h"

#include <algorithm>
#include <stdexcept>

#include "scenario/scenario_error.h"

namespace hublab {

LeafKind parse_leaf_kind(const std::string& text, const std::string& field) {
  if (text == "random-action") return LeafKind::RandomAction;
  if (text == "random-arm") return LeafKind::RandomArm;
  if (text == "best-arm") return LeafKind::BestArm;
  if (text == "best-arm-particle") return LeafKind::BestArmParticle;
  if (text == "posterior") return LeafKind::Posterior;
  throw ScenarioError(field, "\"" + text + "\" is not one of: random-action, random-arm, best-arm, best-arm-particle, posterior");
}

bool needs_posteriors(LeafKind kind) { return kind == LeafKind::BestArm || kind == LeafKind::Posterior; }

HubLeafEstimator::HubLeafEstimator(HubPlanningModel& model, HistoryPosteriors* posteriors, LeafKind kind)
    : model_(model), posteriors_(posteriors), kind_(kind) {
  if (needs_posteriors(kind) && posteriors == nullptr) throw std::invalid_argument("HubLeafEstimator: posteriors required");
}

void HubLeafEstimator::begin_search(const ProductBelief& belief, int planning_depth, int steps_left) {
  belief_ = &belief;
  planning_depth_ = planning_depth;
  steps_left_ = steps_left;
  // Leaves ask for sum_{i < n} gamma^i with n at most the steps left (or the depth).
  const std::size_t needed = static_cast<std::size_t>(std::max(steps_left, planning_depth)) + 1;
  if (geometric_.size() < needed) {
    geometric_.assign(1, 0.0);
    double term = 1.0;
    while (geometric_.size() < needed) {
      geometric_.push_back(geometric_.back() + term);
      term *= model_.discount();
    }
  }
}

void HubLeafEstimator::clear(HubNodeData& root) {
  model_.clear_particles();
  root = HubNodeData{};
  if (!posteriors_) return;
  if (!belief_) throw std::logic_error("HubLeafEstimator: the tree was cleared outside a search");
  posteriors_->reset(0, *belief_);
  root.posterior = 0;
  next_posterior_ = 1;
}

void HubLeafEstimator::compacted(std::span<HubNodeData> kept) {
  if (!posteriors_) return;
  // The kept nodes' posteriors, renumbered in the nodes' order (which is the
  // order they were derived in, so handles only move down), the new root's 0.
  scratch_ids_.assign(static_cast<std::size_t>(next_posterior_), -1);
  std::int32_t next = 0;
  std::int32_t last = -1;
  for (HubNodeData& node : kept)
    if (node.posterior >= 0) {
      // Each node's posterior is derived when the node is made (estimate() follows add_child), so handles rise with node ids.
      if (node.posterior <= last) throw std::logic_error("HubLeafEstimator: posterior handles out of the nodes' order");
      last = node.posterior;
      scratch_ids_[static_cast<std::size_t>(node.posterior)] = next;
      node.posterior = next++;
    }
  posteriors_->compact(scratch_ids_);
  next_posterior_ = next;
}

void HubLeafEstimator::set_exact_rewards(bool on) {
  if (on && posteriors_ == nullptr) throw std::invalid_argument("HubLeafEstimator: exact rewards need posteriors");
  exact_rewards_ = on;
}

double HubLeafEstimator::node_reward(const HubNodeData& node, int action) {
  const auto& hub = model_.hub();
  return hub.is_arm(action) ? posteriors_->arm_values(node.posterior)[action] : 0.0 - hub.query_cost(action);
}

void HubLeafEstimator::observations(const HubNodeData&, int action, std::vector<HubPlanningModel::Observation>& out) {
  scratch_.clear();
  model_.hub().observations(action, scratch_);
  for (const auto& o : scratch_) out.push_back(model_.encode(o));
}

double HubLeafEstimator::geometric_sum(int steps) const {
  if (steps <= 0) return 0.0;
  if (static_cast<std::size_t>(steps) < geometric_.size()) return geometric_[static_cast<std::size_t>(steps)];
  return discounted_steps(model_.discount(), steps);
}

double HubLeafEstimator::estimate(const HubPlanningModel::State& s, const Leaf& leaf, Rng& rng) {
  HubNodeData& node = *leaf.data;
  if (posteriors_ && leaf.parent >= 0) {  // a new node: its posterior from its parent's
    const Observation o = model_.decode(leaf.action, *leaf.observation);
    node.posterior = next_posterior_++;
    const double p = posteriors_->try_derive(node.posterior, leaf.parent_data->posterior, leaf.action, o);
    if (p == 0.0) {
      // An enumerated observation the history rules out: probability 0, never visited.
      node.probability = 0.0;
      return 0.0;
    }
    node.probability = p * model_.hub().observation_prior(leaf.action, o);
  }
  const int n = leaf.depth_left;
  switch (kind_) {
    case LeafKind::Posterior: {
      const int depth = planning_depth_ - leaf.depth_left;  // actions taken from the root to reach the leaf
      return posteriors_->greedy_value(node.posterior) * geometric_sum(steps_left_ - depth);
    }
    case LeafKind::BestArm:
      return model_.arm_value(s, posteriors_->greedy_arm(node.posterior)) * geometric_sum(n);
    case LeafKind::BestArmParticle:
      return model_.arm_value(s, model_.best_arm(s)) * geometric_sum(n);
    case LeafKind::RandomArm:
    case LeafKind::RandomAction: {
      const auto& hub = model_.hub();
      const int choices = kind_ == LeafKind::RandomArm ? hub.num_arms() : hub.num_actions();
      double total = 0.0, g = 1.0;
      for (int i = 0; i < n; ++i) {
        const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(choices)));
        const double r = hub.is_arm(a) ? model_.arm_value(s, a) : 0.0 - hub.query_cost(a);
        total += g * r;
        g *= model_.discount();
      }
      return total;
    }
  }
  return 0.0;
}

}  // namespace hublab
