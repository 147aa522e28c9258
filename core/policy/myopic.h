// The myopic value-of-information baseline (after Barnett et al., the paper's
// closest related work): a one-step lookahead on the exact belief.
//
//   Q(a) = E_b[r(a)] + gamma * sum_o P(o | b, a) * V(b_{a,o}),
//   V(b) = max_k E_b[u . d_k] * sum_{i < H - 1} gamma^i,
//
// with b_{a,o} the exact posterior after (a, o) and H the steps left. It takes
// the action of highest Q, breaking ties uniformly at random.
// A query is worth its cost exactly when one answer could change the best arm
// enough; but the policy never looks beyond one step.
#pragma once

#include "belief/history_posteriors.h"
#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {

class MyopicPolicy : public Policy {
 public:
  explicit MyopicPolicy(const PolicyContext& ctx);
  int act(const ProductBelief& belief) override;
  void observe(int, const Observation&) override { ++step_; }
  // The one-step Q of every action at the last decision.
  PolicyInsight inspect() const override;

 private:
  const HubModel& model_;
  HistoryPosteriors posteriors_;
  Rng rng_;
  std::vector<double> q_;
  std::vector<Observation> outcomes_;
  int steps_ = 0;
  int step_ = 0;
  int last_action_ = -1;
};

PolicyEntry myopic_policy_entry();  // "myopic" (no options)

}  // namespace hublab
