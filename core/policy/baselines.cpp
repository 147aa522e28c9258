#include "policy/baselines.h"

#include <stdexcept>

namespace hublab {

PolicyInsight RandomPolicy::inspect() const {
  PolicyInsight in;
  in.summary = "draws uniformly among the " + std::to_string(num_choices_) + (arms_only_ ? " arms" : " actions (arms and teachers)");
  return in;
}

OraclePolicy::OraclePolicy(const PolicyContext& ctx) : model_(ctx.model), truth_(), best_arm_(0), best_action_(0) {
  if (ctx.truth == nullptr) throw std::invalid_argument("oracle: the true state is required");
  truth_ = *ctx.truth;
  best_arm_ = ctx.model.grid().best_arm(truth_);
  best_action_ = best_arm_;
  // Knowing the state, a query's answer is worth nothing and its reward is -cost.
  double best = ctx.model.grid().arm_value(truth_, best_arm_);
  for (int a = ctx.model.num_arms(); a < ctx.model.num_actions(); ++a) {
    if (-ctx.model.query_cost(a) > best) {
      best = -ctx.model.query_cost(a);
      best_action_ = a;
    }
  }
}

Estimates OraclePolicy::estimates(const ProductBelief&) const {
  const auto& grid = model_.grid();
  Estimates e{grid.utilities().row(truth_.utility).transpose(), Eigen::VectorXd(grid.num_arms())};
  for (int k = 0; k < grid.num_arms(); ++k) e.arm_values[k] = grid.arm_value(truth_, k);
  return e;
}

PolicyInsight OraclePolicy::inspect() const {
  PolicyInsight in;
  in.summary = best_action_ == best_arm_
                   ? "knows the true state and always pulls " + model_.scenario().arms[static_cast<std::size_t>(best_arm_)] + ", the truly best arm"
                   : "knows the true state: every arm is worth less than " + model_.action_name(best_action_) +
                         " costs, so it always does that (the answer tells it nothing new)";
  return in;
}

namespace {

PolicyEntry random_entry(const char* name, const char* summary, bool arms_only) {
  return {name, summary, [arms_only](PolicyOptions&, const Scenario&) {
            return PolicyRecipe{[arms_only](const PolicyContext& ctx) { return std::make_unique<RandomPolicy>(ctx, arms_only); }};
          }};
}

}  // namespace

PolicyEntry random_policy_entry() { return random_entry("random", "uniform over all actions, arms and teachers", false); }
PolicyEntry random_arms_policy_entry() { return random_entry("random-arms", "uniform over the arms", true); }

PolicyEntry oracle_policy_entry() {
  return {"oracle", "the best action given the true state: the truly best arm, or the cheapest query if every arm is worth less (reads the true state)", [](PolicyOptions&, const Scenario&) {
            return PolicyRecipe{[](const PolicyContext& ctx) { return std::make_unique<OraclePolicy>(ctx); }, Selection::Specific, true};
          }};
}

}  // namespace hublab
