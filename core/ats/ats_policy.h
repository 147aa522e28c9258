// Active Teacher Selection: plan each step with POMCPOW on the HUB-POMDP from
// the agent's exact belief (root particles are drawn from it), act, and update
// the exact belief with what the step revealed.
#pragma once

#include <memory>

#include "ats/hub_planning_model.h"
#include "ats/leaf_values.h"
#include "belief/history_posteriors.h"
#include "planner/pomcpow.h"
#include "policy/policy.h"

namespace hublab {

struct AtsOptions {
  planner::PomcpowOptions search;
  // The discount inside the tree; negative means the scenario's (the paper's
  // "finite" variant plans with 1).
  double planning_discount = -1.0;
  LeafKind leaf = LeafKind::BestArm;
  // Tree rewards from each node's exact posterior instead of the particle's
  // (needs a leaf kind with posteriors; see HubLeafEstimator).
  bool exact_rewards = false;
};

class AtsPolicy : public Policy {
 public:
  // The model's selection mode decides between ats (specific) and ats-general.
  AtsPolicy(const PolicyContext& ctx, AtsOptions options);
  int act(const ProductBelief& belief) override;
  void observe(int action, const Observation& obs) override;
  // The last search's tree, for inspection.
  planner::TreeSummary last_search() const { return planner_.summary(); }

 private:
  const HubModel& model_;
  AtsOptions options_;
  HubPlanningModel planning_;
  std::unique_ptr<HistoryPosteriors> posteriors_;
  HubLeafEstimator estimator_;
  planner::Pomcpow<HubPlanningModel> planner_;
  int steps_ = 0;
  int step_ = 0;
};

}  // namespace hublab
