// How POMCPOW backs an action node's value up, chosen at compile time:
// Pomcpow<Model, SampledBackup> or Pomcpow<Model, ExpectedBackup>. Each rule
// names the data it keeps per observation node (NodeValue) and per action
// node (ActionValue), which the search tree stores (planner/search_tree.h),
// and the backup of one simulation through (h, ha).
#pragma once

#include <algorithm>
#include <limits>

#include "planner/pomcpow_options.h"

namespace hublab::planner {

// POMCPOW's: Q(ha) is the running mean of the returns sampled through it.
struct SampledBackup {
  static constexpr bool kExpected = false;
  struct NodeValue {};
  struct ActionValue {};

  // The backup of one simulation through (h, ha) that earned `reward` and returned `total` (N(ha) already counts it).
  template <class Tree>
  static void update(Tree& tree, int /*h*/, int ha, double /*reward*/, double total, double /*gamma*/, const PomcpowOptions&) {
    auto& node = tree.act(ha);
    node.v += (total - node.v) / node.n;
  }
};

// Q(ha) = mean reward + gamma * sum_o P(o | h, a) V(hao), over the generated
// observation children with the exact probabilities the leaf estimator
// supplies; observations not generated yet count at the leaf value of h.
// V(c) = max over tried actions of Q(ca) (c's leaf value before any), or at
// least c's leaf value with leaf_is_lower_bound. This is the Bellman backup
// of the belief MDP on the part of the tree built so far: it removes the
// noise of sampling observations, which otherwise swamps small differences
// in the value of information. UCB still decides where the tree grows. Needs
// an estimator with observation probabilities
// (LeafEstimator::has_observation_probabilities).
struct ExpectedBackup {
  static constexpr bool kExpected = true;
  // P(o | parent), the leaf value, and V(h).
  struct NodeValue {
    double probability = 1.0;
    double leaf_value = 0.0;
    double value = 0.0;
  };
  struct ActionValue {
    double reward_mean = 0.0;  // of the rewards sampled through the action node
  };

  template <class Tree>
  static void update(Tree& tree, int h, int ha, double reward, double total, double gamma, const PomcpowOptions& options) {
    (void)total;
    auto& node = tree.act(ha);
    // Mean reward, then the probability-weighted values of the children.
    double& reward_mean = tree.action_value(ha).reward_mean;
    reward_mean += (reward - reward_mean) / node.n;
    // Observations not generated yet keep the parent's leaf value.
    double weight = 0.0, sum = 0.0;
    for (int c = node.first_child; c >= 0; c = tree.obs(c).next_sibling) {
      const NodeValue& child = tree.value(c);
      weight += child.probability;
      sum += child.probability * child.value;
    }
    if (weight < 1.0) sum += (1.0 - weight) * tree.value(h).leaf_value;
    else sum /= weight;
    node.v = reward_mean + gamma * sum;
    update_node_value(tree, h, options);
  }

  // V(h): the best value of the actions tried at h (the leaf value until one
  // is), and never below the leaf value when that is the value of a policy
  // the agent could follow (leaf_is_lower_bound).
  template <class Tree>
  static void update_node_value(Tree& tree, int h, const PomcpowOptions& options) {
    const auto& node = tree.obs(h);
    NodeValue& value = tree.value(h);
    double best = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < node.n_tried; ++i) {
      const auto& a = tree.act(node.act_begin + i);
      if (a.n > 0) best = std::max(best, a.v);
    }
    if (best == -std::numeric_limits<double>::infinity() || (options.leaf_is_lower_bound && value.leaf_value > best)) best = value.leaf_value;
    value.value = best;
  }
};

}  // namespace hublab::planner
