#include "ats/ats_policy.h"

namespace hublab {
namespace {

planner::PomcpowOptions seeded(planner::PomcpowOptions o, std::uint64_t seed) {
  o.seed = seed;
  return o;
}

}  // namespace

AtsPolicy::AtsPolicy(const PolicyContext& ctx, AtsOptions options)
    : model_(ctx.model), options_(std::move(options)),
      planning_(ctx.model, options_.planning_discount < 0 ? ctx.model.discount() : options_.planning_discount),
      posteriors_(needs_posteriors(options_.leaf) || options_.exact_rewards ? std::make_unique<HistoryPosteriors>(ctx.model)
                                                                             : nullptr),
      estimator_(planning_, posteriors_.get(), options_.leaf),
      planner_(planning_, seeded(options_.search, ctx.seed)),
      steps_(ctx.steps) {
  estimator_.set_exact_rewards(options_.exact_rewards);
}

int AtsPolicy::act(const ProductBelief& belief) {
  planning_.set_root_belief(belief);
  estimator_.begin_search(belief, planner_.planning_depth(), steps_ - step_);
  return planner_.plan([this](Rng& rng) { return planning_.sample_particle(rng); }, estimator_);
}

void AtsPolicy::observe(int action, const Observation& obs) {
  ++step_;
  planner_.advance(action, planning_.encode(obs));
}

}  // namespace hublab
