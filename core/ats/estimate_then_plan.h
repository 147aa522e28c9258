// "estimate-then-plan": the two-stage answer to teachers of unknown
// rationality, against which ATS over the joint belief (betas in the hidden
// state) is measured.
//
// 1. Explore for T steps at random: each step pulls a uniformly random arm or
//    asks a uniformly random teacher (one draw for which, one for whom).
// 2. Estimate each unknown teacher's beta with the paper's estimator (section
//    4.2, estimation/rationality.h): beta-hat_m = ln(1 / P_m - 1) is beta_m
//    times the utility gap of the most asked pair, whose size the agent does
//    not know; it divides by the gap's prior mean E|u_a - u_b| (the grid's
//    prior). A teacher the estimator leaves undefined (never asked the pair, a
//    tied vote) keeps its prior mean beta; a negative estimate is taken as 0.
// 3. Plan with those betas as if known: a fresh model of the HUB with the
//    estimates, its exact belief rebuilt from every observation so far, and a
//    planner (`plan`: myopic or ats-posterior at its defaults) for the rest of
//    the episode. The betas are never revised.
//
// A known teacher keeps its beta throughout.
#pragma once

#include <memory>
#include <vector>

#include "estimation/rationality.h"
#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {

struct EstimateThenPlanOptions {
  int exploration_steps = 50;          // T
  PolicyRecipe planner;                // builds the stage-3 planner on the estimated model
  std::string planner_name = "myopic";
};

class EstimateThenPlanPolicy : public Policy {
 public:
  EstimateThenPlanPolicy(const PolicyContext& ctx, EstimateThenPlanOptions options);
  int act(const ProductBelief& belief) override;
  void observe(int action, const Observation& obs) override;
  Estimates estimates(const ProductBelief& belief) const override;
  // Stage 3's planner's insight, its summary opened with the betas it plans with.
  PolicyInsight inspect() const override;

 private:
  void estimate_and_plan();

  const HubModel& model_;
  EstimateThenPlanOptions options_;
  // The episode's context, for the stage-3 planner on the estimated model.
  std::uint64_t planner_seed_;
  int run_, steps_;
  std::function<double()> clock_;
  Rng rng_;
  AnswerCounts counts_;
  std::vector<std::pair<int, Observation>> history_;  // everything observed before stage 3
  int steps_taken_ = 0;
  std::vector<double> betas_;
  std::shared_ptr<const HubModel> estimated_model_;  // before the belief and planner, which refer to it
  std::unique_ptr<ProductBelief> belief_;
  std::unique_ptr<Policy> planner_;
};

// "estimate-then-plan": options T (exploration steps, default 50) and plan (myopic or ats-posterior).
PolicyEntry estimate_then_plan_policy_entry();

// The prior mean of |u_a - u_b| under the scenario's utility prior (items independent).
double prior_mean_gap(const Scenario& scenario, int item_a, int item_b);

}  // namespace hublab
