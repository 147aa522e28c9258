// What values a new leaf of the search tree: a rollout policy, a value
// function, or anything else (planner/leaf_estimators.h holds stock ones).
//
// An estimator may keep data of its own in every observation node: its
// Payload, a type it names (NoPayload by default). The tree stores one per
// node beside the node and moves it with the node when tree reuse renumbers
// the tree, so per-node data cannot fall out of step with the nodes (the ATS
// estimator keeps each node's exact posterior there: ats/leaf_values.h).
#pragma once

#include <span>
#include <vector>

#include "random/rng.h"

namespace hublab::planner {

// The payload of an estimator that keeps none.
struct NoPayload {};

// Where a leaf estimate is asked for: the new observation node `node`, reached
// from observation node `parent` by `action` and `observation`, with
// `depth_left` steps of the planning horizon left below it, and the node's
// payload and its parent's. With estimate_at_depth_limit, an existing node
// reached with no depth left is also valued: then parent = action = -1,
// parent_data = nullptr and depth_left = 0; with ExpectedBackup a fresh root
// (a search that does not continue a reused tree) is valued in the same way.
// Node ids are valid during one search.
template <class Observation, class Payload = NoPayload>
struct Leaf {
  int node = 0;
  int parent = 0;
  int action = 0;
  const Observation* observation = nullptr;
  int depth_left = 0;
  Payload* data = nullptr;                // the node's payload, for the estimator to fill
  const Payload* parent_data = nullptr;   // the parent's (nullptr for a node valued at the depth limit)
};

template <class State, class Observation, class Payload = NoPayload>
class LeafEstimator {
 public:
  using Data = Payload;
  virtual ~LeafEstimator() = default;
  virtual double estimate(const State& s, const Leaf<Observation, Payload>& leaf, Rng& rng) = 0;
  // The tree was emptied; `root` is the new root's payload.
  virtual void clear(Payload& /*root*/) {}
  // Tree reuse kept only the subtree of the step taken, renumbered from 0 in
  // the same order: `kept` are the kept nodes' payloads in their new order
  // (the new root first). Whatever they refer to elsewhere may be compacted.
  virtual void compacted(std::span<Payload> /*kept*/) {}
  // An estimator that knows the exact expected reward of an action at a node
  // (for example from the node's exact posterior) may return it here; the
  // tree then uses it instead of the sampled reward (a Rao-Blackwellisation:
  // same expectation, less variance). The default keeps sampled rewards.
  virtual bool has_node_rewards() const { return false; }
  virtual double node_reward(const Payload& /*node*/, int /*action*/) { return 0.0; }
  // For ExpectedBackup: P(o | h, a) of the observation that created the node
  // of `data`, valid once estimate() has been called for it.
  virtual bool has_observation_probabilities() const { return false; }
  virtual double observation_probability(const Payload& /*data*/) { return 1.0; }
  // For expand_all_observations: every observation `action` can produce at the node of `data`.
  virtual bool enumerates_observations() const { return false; }
  virtual void observations(const Payload& /*data*/, int /*action*/, std::vector<Observation>& /*out*/) {}
};

}  // namespace hublab::planner
