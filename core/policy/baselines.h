// Reference policies of the paper's section 5.1 that need no estimation:
//   random       uniform over every action (arms and teachers);
//   random-arms  uniform over the arms;
//   oracle       the best action given the true state (it reads the true
//                state: a reference line, not an agent): the truly best arm,
//                unless every arm is worth less than the cheapest query, whose
//                answer it does not need but whose cost is then the smaller
//                loss (paper-recommendation state 3: every arm yields -2 and a
//                query costs 0). Ties go to the arm.
#pragma once

#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {

class RandomPolicy : public Policy {
 public:
  // arms_only: draw among the arms only.
  RandomPolicy(const PolicyContext& ctx, bool arms_only)
      : num_choices_(arms_only ? ctx.model.num_arms() : ctx.model.num_actions()), arms_only_(arms_only), rng_(ctx.seed) {}
  int act(const ProductBelief&) override { return static_cast<int>(rng_.below(static_cast<std::uint64_t>(num_choices_))); }
  PolicyInsight inspect() const override;

 private:
  int num_choices_;
  bool arms_only_;
  Rng rng_;
};

class OraclePolicy : public Policy {
 public:
  // Requires ctx.truth.
  explicit OraclePolicy(const PolicyContext& ctx);
  int act(const ProductBelief&) override { return best_action_; }
  // The truth itself: the oracle's estimates are exact.
  Estimates estimates(const ProductBelief& belief) const override;
  PolicyInsight inspect() const override;

 private:
  const HubModel& model_;
  HubState truth_;
  int best_arm_;
  int best_action_;
};

PolicyEntry random_policy_entry();       // "random"
PolicyEntry random_arms_policy_entry();  // "random-arms"
PolicyEntry oracle_policy_entry();       // "oracle"

}  // namespace hublab
