// kg: the knowledge gradient on the exact belief (Frazier, Powell and Dayanik,
// "A knowledge-gradient policy for sequential information collection", SIAM
// J. Control Optim. 2008; in its online form, Ryzhov, Powell and Frazier, "The
// knowledge gradient algorithm for a general class of online learning
// problems", Oper. Res. 2012). With mu_k the posterior mean value of arm k,
//
//   nu(a)  = E[ max_k mu_k after a's outcome ] - max_k mu_k     (the value of a's information)
//   Q(a)   = r(a) + W nu(a),  W = sum_{i=1}^{H-1} gamma^i        (it pays on every later step)
//
// with r(a) the action's expected reward (an arm's mean value, or minus a
// query's cost) and H the steps left; it takes the action of highest Q,
// breaking ties uniformly at random. nu is exact: every outcome is enumerated.
//
// KG(*) (Frazier and Powell, "Paradoxes in learning and the marginal value of
// information", Decision Analysis 2010), option repeat = R > 1: the value of
// information need not be concave, and here it is not (one answer of a teacher
// whose rationality is unknown says little, several say much: whether the
// teacher is consistent), so nu is replaced by the best value per observation
// of m observations of a, nu*(a) = max over m in {1, 2, 4, ..., <= R} of
// nu_m(a) / m; nu_m for m > 1 is exact for a query when the agent chooses the
// pairs (the answers' count is binomial), and otherwise estimated from
// `samples` sequences of m outcomes drawn from the posterior predictive (one
// state drawn per sequence, then its outcomes; the policy's own random
// stream): policy/repeated_queries.h.
//
// With repeat = 1, Q(a) differs from myopic's value by the same constant for
// every action (myopic values the next belief at max_k mu_k times W): kg
// decides as myopic does, which tests/policy/knowledge_gradient_test.cpp checks.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "belief/history_posteriors.h"
#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "policy/repeated_queries.h"
#include "random/rng.h"

namespace hublab {
namespace {

struct KgOptions {
  int repeat = 1;    // R: the most observations of one action valued together (KG(*) when > 1)
  int samples = 64;  // sequences drawn per action and m > 1
};

class KnowledgeGradientPolicy : public Policy {
 public:
  KnowledgeGradientPolicy(const PolicyContext& ctx, KgOptions options)
      : model_(ctx.model), options_(options), posteriors_(ctx.model), repeated_(options.repeat > 1 ? std::make_unique<RepeatedQueries>(ctx.model) : nullptr), rng_(ctx.seed), steps_(ctx.steps) {}

  int act(const ProductBelief& belief) override {
    posteriors_.reset(0, belief);
    const double g = model_.discount();
    const double weight = g * discounted_steps(g, steps_ - step_ - 1);
    const double now = posteriors_.greedy_value(0);
    q_.assign(static_cast<std::size_t>(model_.num_actions()), 0.0);
    nu_.assign(q_.size(), 0.0);
    for (int a = 0; a < model_.num_actions(); ++a) {
      double after = 0.0;  // E[max_k mu_k after one outcome], over every outcome
      outcomes_.clear();
      model_.observations(a, outcomes_);
      for (const auto& o : outcomes_) {
        const double p = posteriors_.try_derive(1, 0, a, o);
        if (p > 0.0) after += model_.observation_prior(a, o) * p * posteriors_.greedy_value(1);
      }
      double nu = after - now;
      if (options_.repeat > 1) nu = std::max(nu, best_value_per_observation(belief, a, now));
      nu_[static_cast<std::size_t>(a)] = nu;
      const double reward = model_.is_arm(a) ? posteriors_.arm_values(0)[a] : 0.0 - model_.query_cost(a);
      q_[static_cast<std::size_t>(a)] = reward + weight * nu;
    }
    for (double q : q_)
      if (!std::isfinite(q)) throw std::logic_error("kg: an action value is not finite (a bug: please report the scenario and seed)");
    // Ties (to rounding) broken uniformly at random, as myopic does.
    const double best = *std::max_element(q_.begin(), q_.end());
    const double tolerance = 1e-9 * std::max(1.0, std::abs(best));
    int ties = 0;
    for (double q : q_) ties += q >= best - tolerance;
    auto pick = static_cast<int>(rng_.below(static_cast<std::uint64_t>(ties)));
    for (int a = 0; a < model_.num_actions(); ++a)
      if (q_[static_cast<std::size_t>(a)] >= best - tolerance && pick-- == 0) {
        last_action_ = a;
        break;
      }
    return last_action_;
  }

  void observe(int, const Observation&) override { ++step_; }

  PolicyInsight inspect() const override {
    PolicyInsight in;
    in.kind = "lookahead";
    const std::string what = options_.repeat > 1 ? "KG(*): reward plus the best value of information per observation over up to " +
                                                       std::to_string(options_.repeat) + " observations"
                                                 : "the knowledge gradient: reward plus the value of one observation's information";
    if (last_action_ < 0) {
      in.summary = "values each action by " + what;
      return in;
    }
    for (int a = 0; a < model_.num_actions(); ++a) in.actions.push_back({a, q_[static_cast<std::size_t>(a)], -1});
    in.summary = "chose " + model_.action_name(last_action_) + " by " + what + " (" +
                 std::to_string(nu_[static_cast<std::size_t>(last_action_)]) + " per step after this one)";
    return in;
  }

 private:
  // max over m in {2, 4, ..., <= R} of nu_m(a) / m (nu_m exact or from sampled sequences: policy/repeated_queries.h).
  double best_value_per_observation(const ProductBelief& belief, int a, double now) {
    const std::vector<int> ms = doubling_counts(options_.repeat);
    const std::vector<double> after = repeated_->expected_best_after(belief, a, ms, options_.samples, rng_);
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < ms.size(); ++j) best = std::max(best, (after[j] - now) / ms[j]);
    return best;
  }

  const HubModel& model_;
  KgOptions options_;
  HistoryPosteriors posteriors_;  // slot 0 the belief, slot 1 each one-outcome posterior in turn
  std::unique_ptr<RepeatedQueries> repeated_;  // KG(*) only (it holds |U|-sized tables)
  Rng rng_;
  std::vector<double> q_, nu_;
  std::vector<Observation> outcomes_;
  int steps_ = 0;
  int step_ = 0;
  int last_action_ = -1;
};

}  // namespace

PolicyEntry kg_policy_entry() {
  return {"kg",
          "the knowledge gradient on the exact belief (Frazier, Powell and Dayanik 2008); repeat > 1: KG(*), the best value of "
          "information per observation over repeated observations (Frazier and Powell 2010)",
          [](PolicyOptions& opts, const Scenario& sc) {
            KgOptions o;
            o.repeat = opts.get_int("repeat", 1, 1, 1024, "the most observations of one action valued together (1: KG; more: KG(*))");
            o.samples = opts.get_int("samples", 64, 1, 1'000'000, "repeat > 1: sequences of outcomes drawn per action");
            PolicyRecipe r{[o](const PolicyContext& ctx) { return std::make_unique<KnowledgeGradientPolicy>(ctx, o); }};
            // Two posterior slots, and the repeated observations' (one per observation of a sequence).
            r.memory_bytes = [g = grid_counts(sc), repeat = o.repeat, summaries = lookahead_summary_bytes(sc)](int) {
              return HistoryPosteriors::memory_bytes(g, 2, 0) + summaries + (repeat > 1 ? RepeatedQueries::memory_bytes(g, repeat) : 0.0);
            };
            r.step_work = [g = grid_counts(sc), a = lookahead_answer_work(sc), extra = RepeatedQueries::step_work(sc, o.repeat, o.samples)] {
              StepWork w = one_step_lookahead_work(g, a, false);  // and, for repeat > 1, every action's repeated observations
              w.posterior_visits += extra.posterior_visits;
              w.posteriors += extra.posteriors;
              return w;
            };
            return r;
          }};
}

}  // namespace hublab
