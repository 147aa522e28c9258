// Active Teacher Selection: plan each step with POMCPOW on the HUB-POMDP from
// the agent's exact belief (root particles are drawn from it), act, and update
// the exact belief with what the step revealed.
#pragma once

#include <memory>

#include "ats/hub_planning_model.h"
#include "ats/leaf_values.h"
#include "belief/history_posteriors.h"
#include "belief/particle_belief.h"
#include "ats/ats_search.h"
#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "policy/repeated_queries.h"

namespace hublab {

struct AtsOptions {
  planner::PomcpowOptions search;
  // The backup rule (planner/backups.h): expected needs posteriors.
  bool expected_backup = false;
  // The discount inside the tree; negative means the scenario's (the paper's
  // "finite" variant plans with 1).
  double planning_discount = -1.0;
  LeafKind leaf = LeafKind::BestArm;
  // Tree rewards from each node's exact posterior instead of the particle's
  // (needs a leaf kind with posteriors; see HubLeafEstimator).
  bool exact_rewards = false;
  // Root particles from the original code's particle filter of this many
  // particles (belief/particle_belief.h) instead of the exact belief; 0: the
  // exact belief. Leaf values that use posteriors still use exact ones.
  int filter_particles = 0;
  // Repeated questions (docs/ATS.md, "Teachers of unknown rationality"):
  // after each search, the best plan "ask one query action m times, m in {2,
  // 4, ..., <= repeats}, then exploit" (policy/repeated_queries.h, valued
  // exactly: counts beyond its work budget are left out) is compared with the
  // search, and its first action (a query; with repeat_pulls possibly a pull)
  // taken when it is worth more than every root action's Q. Both are values of
  // policies the agent can follow (with
  // expected backups and posterior leaves), so the better is taken. 0 or 1: off.
  int repeats = 0;
  // With repeats: the plan asks its question until stopping is worth more
  // (RepeatedQueries::best_stopping_plan: optimal stopping on the answers'
  // counts, at most `repeats` answers) instead of a fixed count.
  bool repeat_stopping = false;
  // With repeat_stopping: the arms' stopping plans compete too (pull one arm until
  // stopping pays: RepeatedQueries::pull_stopping_value).
  bool repeat_pulls = false;
  // With repeat_stopping: cross-checks compete too (the best question's plan asked in
  // turn of a second teacher: RepeatedQueries::cross_check_value).
  bool repeat_cross_checks = false;
  // The most bytes of stored posterior factors in the tree (belief/history_posteriors.h): past it a node's
  // factor is computed again when needed; every result is the same, only slower. The memory estimate counts it.
  double posterior_budget_bytes = 64.0 * 1024 * 1024;
  // Query outcomes' posterior means from marginals of the parent's weights
  // (belief/query_marginals.h): Auto where the grid's cost says they pay,
  // Never the direct pass; the results agree up to rounding.
  QuerySummaries query_summaries = QuerySummaries::Auto;
};

class AtsPolicy : public Policy {
 public:
  // The model's selection mode decides between ats (specific) and ats-general.
  AtsPolicy(const PolicyContext& ctx, AtsOptions options);
  int act(const ProductBelief& belief) override;
  void observe(int action, const Observation& obs) override;
  // The last search: root actions' visits and Q, the most visited path, the tree's size.
  PolicyInsight inspect() const override;

 private:
  const HubModel& model_;
  AtsOptions options_;
  HubPlanningModel planning_;
  std::unique_ptr<HistoryPosteriors> posteriors_;
  std::unique_ptr<ParticleBelief> filter_;  // belief=particles only
  HubLeafEstimator estimator_;
  std::unique_ptr<AtsSearch> search_;  // POMCPOW under the chosen backup rule
  std::unique_ptr<RepeatedQueries> repeated_;  // with repeats >= 2 only (it holds |U|-sized tables); draws nothing
  RepeatedQueries::Plan last_plan_;  // the last step's best repeated plan (action -1: none, or off)
  bool took_plan_ = false;           // whether the last step took that plan's first query
  int steps_ = 0;
  int step_ = 0;
  int last_action_ = -1;
  planner::TreeSummary last_search_;  // taken before observe() moves the root
};

// The ATS family, one entry each (options: see ats_policy.cpp's getters, or `hublab list`):
PolicyEntry ats_policy_entry();            // "ats": the paper's settings, specific selection
PolicyEntry ats_general_policy_entry();    // "ats-general": general selection
PolicyEntry ats_posterior_policy_entry();  // "ats-posterior": posterior leaf values (docs/ATS.md)

}  // namespace hublab
