#include "policy/myopic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hublab {

MyopicPolicy::MyopicPolicy(const PolicyContext& ctx)
    : model_(ctx.model), posteriors_(ctx.model), rng_(ctx.seed), steps_(ctx.steps) {}

int MyopicPolicy::act(const ProductBelief& belief) {
  posteriors_.reset(0, belief);
  const double g = model_.discount();
  // V(b) = max_k E_b[v_k] times the worth of the steps left after this one.
  const double horizon = discounted_steps(g, steps_ - step_ - 1);
  q_.assign(static_cast<std::size_t>(model_.num_actions()), 0.0);
  for (int a = 0; a < model_.num_actions(); ++a) {
    // sum_o P(o | b, a) V(b_o); slot 1 holds each posterior b_o in turn.
    double future = 0.0;
    outcomes_.clear();
    model_.observations(a, outcomes_);
    for (const auto& o : outcomes_) {
      const double p = posteriors_.try_derive(1, 0, a, o);
      if (p > 0.0) future += model_.observation_prior(a, o) * p * posteriors_.greedy_value(1);
    }
    const double immediate = model_.is_arm(a) ? posteriors_.arm_values(0)[a] : 0.0 - model_.query_cost(a);
    q_[static_cast<std::size_t>(a)] = immediate + g * horizon * future;
  }
  // Ties (to rounding) are broken uniformly at random: the order of the arms
  // must not matter (in the paper's tasks the first arm is always the best).
  const double best = *std::max_element(q_.begin(), q_.end());
  for (double q : q_)
    if (!std::isfinite(q)) throw std::logic_error("myopic: an action value is not finite (a bug: please report the scenario and seed)");
  const double tolerance = 1e-9 * std::max(1.0, std::abs(best));
  int ties = 0;
  for (double q : q_) ties += q >= best - tolerance;
  auto pick = static_cast<int>(rng_.below(static_cast<std::uint64_t>(ties)));
  last_action_ = 0;
  for (int a = 0; a < model_.num_actions(); ++a)
    if (q_[static_cast<std::size_t>(a)] >= best - tolerance && pick-- == 0) {
      last_action_ = a;
      break;
    }
  return last_action_;
}

PolicyInsight MyopicPolicy::inspect() const {
  PolicyInsight in;
  in.kind = "lookahead";
  if (last_action_ < 0) {
    in.summary = "values each action by its reward plus the best arm's value after one more observation";
    return in;
  }
  for (int a = 0; a < model_.num_actions(); ++a) in.actions.push_back({a, q_[static_cast<std::size_t>(a)], -1});
  in.summary = "chose " + model_.action_name(last_action_) + ": highest one-step value of information";
  return in;
}

PolicyEntry myopic_policy_entry() {
  return {"myopic", "one-step value of information on the exact belief (after Barnett et al.)", [](PolicyOptions&, const Scenario& sc) {
            PolicyRecipe r{[](const PolicyContext& ctx) { return std::make_unique<MyopicPolicy>(ctx); }};
            // Two posterior slots: the belief and one outcome at a time.
            r.memory_bytes = [g = grid_counts(sc), summaries = lookahead_summary_bytes(sc)](int) {
              return HistoryPosteriors::memory_bytes(g, 2, 0) + summaries;
            };
            r.step_work = [g = grid_counts(sc), a = lookahead_answer_work(sc)] { return one_step_lookahead_work(g, a, false); };
            return r;
          }};
}

}  // namespace hublab
