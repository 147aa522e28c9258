#include "ats/estimate_then_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ats/ats_policy.h"
#include "policy/myopic.h"
#include "scenario/validate.h"

namespace hublab {
namespace {

// The prior weights of an item's levels, normalised (uniform when the prior is).
std::vector<double> level_weights(const Scenario& sc, int item) {
  const auto i = static_cast<std::size_t>(item);
  std::vector<double> w = sc.prior.utility.empty() ? std::vector<double>(sc.utility_levels[i].size(), 1.0) : sc.prior.utility[i];
  double total = 0.0;
  for (double x : w) total += x;
  for (double& x : w) x /= total;
  return w;
}

// The HUB of `model` planned with `betas` as if known. The grid's list of
// distributions is written back (the model's copy of a generated list drops
// it) so that the new model builds the same grid.
Scenario estimated_hub(const HubModel& model, const std::vector<double>& betas) {
  Scenario sc = with_known_betas(model.scenario(), betas);
  if (sc.arm_distributions.empty()) {
    const auto& d = model.grid().distributions();
    for (Eigen::Index r = 0; r < d.rows(); ++r) sc.arm_distributions.emplace_back(d.row(r).begin(), d.row(r).end());
  }
  sc.tasks.clear();  // the planner needs no world
  return sc;
}

std::string format_beta(double beta) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", beta);
  return text;
}

}  // namespace

double prior_mean_gap(const Scenario& sc, int a, int b) {
  const auto wa = level_weights(sc, a), wb = level_weights(sc, b);
  const auto& la = sc.utility_levels[static_cast<std::size_t>(a)];
  const auto& lb = sc.utility_levels[static_cast<std::size_t>(b)];
  double gap = 0.0;
  for (std::size_t i = 0; i < la.size(); ++i)
    for (std::size_t j = 0; j < lb.size(); ++j) gap += wa[i] * wb[j] * std::abs(la[i] - lb[j]);
  return gap;
}

EstimateThenPlanPolicy::EstimateThenPlanPolicy(const PolicyContext& ctx, EstimateThenPlanOptions options)
    : model_(ctx.model),
      options_(std::move(options)),
      planner_seed_(derive_seed(ctx.seed, {0x9e5a})),
      run_(ctx.run),
      steps_(ctx.steps),
      clock_(ctx.clock),
      rng_(ctx.seed),
      counts_(ctx.model.grid().num_items(), ctx.model.num_teachers()) {
  if (model_.selection() != Selection::Specific) throw std::invalid_argument("estimate-then-plan: needs specific teacher selection");
}

int EstimateThenPlanPolicy::act(const ProductBelief&) {
  if (steps_taken_ < options_.exploration_steps) {
    const bool pull = rng_.below(2) == 0;
    if (pull) return static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_arms())));
    const auto teacher = static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_teachers())));
    return model_.profile_query_action(teacher, rng_);
  }
  if (!planner_) estimate_and_plan();
  return planner_->act(*belief_);
}

void EstimateThenPlanPolicy::observe(int action, const Observation& obs) {
  ++steps_taken_;
  if (planner_) {
    belief_->update(action, obs);
    planner_->observe(action, obs);
    return;
  }
  counts_.add(model_.scenario(), obs);
  history_.emplace_back(action, obs);
}

void EstimateThenPlanPolicy::estimate_and_plan() {
  const Scenario& sc = model_.scenario();
  const PaperRationalityEstimate e = estimate_rationality_paper(counts_);
  const double gap = e.item_a >= 0 ? prior_mean_gap(sc, e.item_a, e.item_b) : 0.0;
  betas_.clear();
  for (int m = 0; m < sc.num_teachers(); ++m) {
    const Teacher& t = sc.teachers[static_cast<std::size_t>(m)];
    const PaperTeacherEstimate& te = e.teachers[static_cast<std::size_t>(m)];
    if (!t.beta_unknown()) betas_.push_back(t.beta);
    else if (te.defined && gap > 0.0) betas_.push_back(std::max(0.0, te.beta_hat) / gap);
    else betas_.push_back(prior_mean_beta(sc, m));
  }
  estimated_model_ = std::make_shared<const HubModel>(estimated_hub(model_, betas_), Selection::Specific);
  belief_ = std::make_unique<ProductBelief>(*estimated_model_);
  for (const auto& [action, obs] : history_) belief_->update(action, obs);
  history_.clear();
  const PolicyContext ctx{*estimated_model_, planner_seed_, run_, steps_ - steps_taken_, nullptr, clock_};
  planner_ = options_.planner.make(ctx);
}

Estimates EstimateThenPlanPolicy::estimates(const ProductBelief& belief) const {
  return planner_ ? planner_->estimates(*belief_) : posterior_mean_estimates(belief);
}

PolicyInsight EstimateThenPlanPolicy::inspect() const {
  if (!planner_) {
    PolicyInsight in;
    in.kind = "phase";
    in.summary = "exploring at random: step " + std::to_string(std::min(steps_taken_ + 1, options_.exploration_steps)) + " of " +
                 std::to_string(options_.exploration_steps) + ", pulling an arm or asking any teacher";
    return in;
  }
  PolicyInsight in = planner_->inspect();
  std::string betas;
  for (std::size_t m = 0; m < betas_.size(); ++m)
    betas += (m > 0 ? ", " : "") + model_.scenario().teachers[m].name + " " + format_beta(betas_[m]);
  in.summary = "planning with " + options_.planner_name + " as if the betas were " + betas + ": " + in.summary;
  return in;
}

PolicyEntry estimate_then_plan_policy_entry() {
  return {"estimate-then-plan",
          "explore at random for T steps, estimate unknown betas by the paper's estimator (section 4.2), then plan as if they were known",
          [](PolicyOptions& opts, const Scenario& sc) {
            EstimateThenPlanOptions o;
            o.exploration_steps = opts.get_int("T", 50, 0, 100'000'000, "exploration steps before the betas are estimated");
            o.planner_name = opts.get_choice("plan", "myopic", {"myopic", "ats-posterior"}, "the planner of stage 3, at its defaults");
            const PolicyEntry inner = o.planner_name == "myopic" ? myopic_policy_entry() : ats_posterior_policy_entry();
            const PolicySpec none{inner.name, {}, {}, inner.name};
            PolicyOptions inner_options(none);
            o.planner = inner.configure(inner_options, sc);  // the estimated HUB has the same shape as `sc`
            PolicyRecipe r{[o](const PolicyContext& ctx) { return std::make_unique<EstimateThenPlanPolicy>(ctx, o); }};
            // The planner's, plus the second model and belief (over utility vectors alone).
            r.memory_bytes = [planner = o.planner.memory_bytes, second = belief_memory_bytes(with_known_betas(sc))](int steps) {
              return second + (planner ? planner(steps) : 0.0);
            };
            // Once planning: the planner's step on the HUB with the betas known, and the belief update over every beta.
            PolicyOptions work_options(none);
            const PolicyRecipe known = inner.configure(work_options, with_known_betas(sc));
            r.step_work = [planner = known.step_work, belief = belief_update_work(grid_counts(sc))] {
              StepWork w = planner();
              w.posterior_visits += belief.posterior_visits;
              w.posteriors += belief.posteriors;
              return w;
            };
            return r;
          }};
}

}  // namespace hublab
