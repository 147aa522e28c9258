// ids: information-directed sampling on the exact belief (Russo and Van Roy,
// "Learning to optimize via information-directed sampling", NeurIPS 2014 and
// Operations Research 2018). With A* the best arm of the true state and v* its
// value:
//
//   Delta(a) = E[v*] - r(a)              the action's expected regret (r: an arm's mean value, or minus a query's cost)
//   g(a)     = I(A*; Y_a)                what its outcome Y_a says about A* (mutual information, in nats)
//
// and it draws its action from the distribution pi over actions that
// minimises the information ratio Delta(pi)^2 / g(pi). The minimum is attained
// by a mix of at most two actions (Russo and Van Roy, Proposition 6), whose
// weight has a closed form; every pair is tried. Everything is exact: E[v*]
// (ProductBelief::expected_best_value), P(A* | belief) and P(A* | belief after
// each outcome) (best_arm_probabilities, ties shared), and the outcomes'
// predictive probabilities. When no action is informative (g = 0 everywhere)
// it takes the least regret. Its insight shows the distribution it drew from.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "belief/history_posteriors.h"
#include "belief/value_order.h"
#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {
namespace {

double entropy(const Eigen::VectorXd& p) {
  double h = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p[i] > 0.0) h -= p[i] * std::log(p[i]);
  return h;
}

// The best mix q a + (1 - q) b of two actions: q in [0, 1] minimising
// (q d_a + (1 - q) d_b)^2 / (q g_a + (1 - q) g_b), and that minimum.
std::pair<double, double> best_mix(double da, double db, double ga, double gb) {
  const auto ratio = [&](double q) {
    const double g = q * ga + (1.0 - q) * gb;
    const double d = q * da + (1.0 - q) * db;
    if (g <= 0.0) return d <= 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return d * d / g;
  };
  // d ratio / dq = 0 away from the ends: q = db / (da - db) - 2 gb / (ga - gb).
  std::pair<double, double> best{1.0, ratio(1.0)};
  if (const double r0 = ratio(0.0); r0 < best.second) best = {0.0, r0};
  if (da != db && ga != gb) {
    const double q = db / (da - db) - 2.0 * gb / (ga - gb);
    if (q > 0.0 && q < 1.0)
      if (const double r = ratio(q); r < best.second) best = {q, r};
  }
  return best;
}

class InformationDirectedPolicy : public Policy {
 public:
  explicit InformationDirectedPolicy(const PolicyContext& ctx)
      : model_(ctx.model), posteriors_(ctx.model), order_(ValueOrder::keep(ctx.model.grid())), rng_(ctx.seed) {}

  int act(const ProductBelief& belief) override {
    const int n = model_.num_actions();
    const ValueOrder* order = order_.get();
    const double best_value = belief.expected_best_value(order);
    const double h_now = entropy(belief.best_arm_probabilities(order));
    posteriors_.reset(0, belief);
    regret_.assign(static_cast<std::size_t>(n), 0.0);
    gain_.assign(static_cast<std::size_t>(n), 0.0);
    for (int a = 0; a < n; ++a) {
      const double reward = model_.is_arm(a) ? posteriors_.arm_values(0)[a] : 0.0 - model_.query_cost(a);
      regret_[static_cast<std::size_t>(a)] = std::max(0.0, best_value - reward);
      // I(A*; Y) = H(A*) - sum_y P(y) H(A* | y).
      double h_after = 0.0;
      outcomes_.clear();
      model_.observations(a, outcomes_);
      for (const auto& o : outcomes_) {
        const double p = posteriors_.try_derive(1, 0, a, o) * model_.observation_prior(a, o);
        if (!(p > 0.0)) continue;
        ProductBelief next = belief;
        next.update(a, o);
        h_after += p * entropy(next.best_arm_probabilities(order));
      }
      gain_[static_cast<std::size_t>(a)] = std::max(0.0, h_now - h_after);  // >= 0 up to rounding
    }
    // The best pair (a, b) and weight q on a; a = b covers a single action.
    int best_a = 0, best_b = 0;
    double best_q = 1.0, best_ratio = std::numeric_limits<double>::infinity();
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) {
        const auto [q, r] = best_mix(regret_[static_cast<std::size_t>(a)], regret_[static_cast<std::size_t>(b)],
                                     gain_[static_cast<std::size_t>(a)], gain_[static_cast<std::size_t>(b)]);
        if (r < best_ratio) {
          best_ratio = r;
          best_a = a;
          best_b = b;
          best_q = q;
        }
      }
    if (!std::isfinite(best_ratio)) {  // nothing informative: the least regret
      best_a = best_b = 0;
      for (int a = 1; a < n; ++a)
        if (regret_[static_cast<std::size_t>(a)] < regret_[static_cast<std::size_t>(best_a)]) best_a = best_b = a;
      best_q = 1.0;
    }
    probability_.assign(static_cast<std::size_t>(n), 0.0);
    probability_[static_cast<std::size_t>(best_a)] += best_q;
    probability_[static_cast<std::size_t>(best_b)] += 1.0 - best_q;
    ratio_ = best_ratio;
    last_action_ = rng_.uniform() < best_q ? best_a : best_b;
    return last_action_;
  }

  PolicyInsight inspect() const override {
    PolicyInsight in;
    in.kind = "sampling";
    if (last_action_ < 0) {
      in.summary = "draws from the mix of actions of least information ratio (regret squared per unit of information about the best arm)";
      return in;
    }
    for (int a = 0; a < model_.num_actions(); ++a) in.actions.push_back({a, probability_[static_cast<std::size_t>(a)], -1});
    in.summary = "drew " + model_.action_name(last_action_) + " from the mix of least information ratio (" +
                 (std::isfinite(ratio_) ? std::to_string(ratio_) : std::string("no action is informative")) + ")";
    return in;
  }

 private:
  const HubModel& model_;
  HistoryPosteriors posteriors_;  // slot 0 the belief, slot 1 each outcome's posterior in turn (predictive probabilities)
  std::unique_ptr<const ValueOrder> order_;  // the best-arm sweeps' sorted values (null: beyond its budget)
  Rng rng_;
  std::vector<double> regret_, gain_, probability_;
  std::vector<Observation> outcomes_;
  double ratio_ = 0.0;
  int last_action_ = -1;
};

}  // namespace

PolicyEntry ids_policy_entry() {
  return {"ids", "information-directed sampling on the exact belief: the mix of least regret squared per unit of information about the best arm (Russo and Van Roy 2014)",
          [](PolicyOptions&, const Scenario& sc) {
            PolicyRecipe r{[](const PolicyContext& ctx) { return std::make_unique<InformationDirectedPolicy>(ctx); }};
            // Two posterior slots, one belief copied per outcome, and the sorted values.
            r.memory_bytes = [g = grid_counts(sc), summaries = lookahead_summary_bytes(sc)](int) {
              return HistoryPosteriors::memory_bytes(g, 2, 0) + summaries + 8.0 * (g.utility_vectors + g.arms * g.distributions) +
                     ValueOrder::kept_bytes(g, ValueOrder::kDefaultBudgetBytes);
            };
            r.step_work = [g = grid_counts(sc), a = lookahead_answer_work(sc)] { return one_step_lookahead_work(g, a, true); };
            return r;
          }};
}

}  // namespace hublab
