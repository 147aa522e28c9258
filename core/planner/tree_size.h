// How deep simulations go and how large a tree can grow, from the options
// alone, so that a run is sized before it starts (Pomcpow::memory_bytes).
#pragma once

#include <algorithm>
#include <cmath>

#include "planner/pomcpow_options.h"

namespace hublab::planner {

// The depth simulations start with: max_depth, limited by eps when gamma < 1.
inline int planning_depth(const PomcpowOptions& o, double gamma) {
  int d = o.max_depth;
  if (gamma < 1.0) d = static_cast<int>(std::min<double>(d, std::ceil(std::log(o.eps) / std::log(gamma))));
  return d;
}

// How large a tree can get, for sizing memory before a run (Pomcpow::memory_bytes).
struct TreeSize {
  double observation_nodes = 0.0;
  double action_nodes = 0.0;
  double particles = 0.0;  // states kept in the nodes' particle beliefs
};

// The largest tree over an episode of `plans` searches, where expanding an
// action creates between `fewest_outcomes` and `most_outcomes` observation
// nodes with expand_all_observations (the fewest and most observations an
// action has), one otherwise. Each query adds at most one expansion and one
// particle per level; every action node is expanded by the query that adds
// it, so action nodes are at most observation nodes / fewest outcomes. The
// budget caps nodes at max_observation_nodes plus the last query's expansion.
// With reuse_tree the tree is the subtree kept from the last step plus one
// search's growth, and a search starts below half the budget (or from a
// cleared tree); the kept subtree is a fraction of the last tree, but one that
// may approach all of it (a model with few likely observations keeps most of
// its tree step after step), so the bound is the budget's. Particles live as
// long as their nodes: with reuse, until the budget clears the tree, at one
// new node per query (POMCPOW's queries end by creating a node unless they
// reach the depth limit).
inline TreeSize tree_size_bound(const PomcpowOptions& o, double gamma, int fewest_outcomes, int most_outcomes, int plans) {
  const bool all = o.expand_all_observations;
  const double q = o.tree_queries, c = all ? most_outcomes : 1, budget = static_cast<double>(o.max_observation_nodes);
  const double depth = std::min<double>(planning_depth(o, gamma), 1e6);
  double nodes = std::min(budget + c, 1.0 + q * c);
  if (o.reuse_tree) nodes = std::min({budget + c, budget / 2.0 + q * c, 1.0 + plans * q * c});
  const double alive = o.reuse_tree ? std::min<double>(plans, std::ceil(budget / 2.0 / std::max(q, 1.0)) + 1.0) : 1.0;
  TreeSize t;
  t.observation_nodes = nodes;
  t.action_nodes = nodes / (all ? std::max(fewest_outcomes, 1) : 1) + 1.0;
  t.particles = alive * q * depth;
  return t;
}

}  // namespace hublab::planner
