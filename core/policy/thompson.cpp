// thompson: Thompson sampling on the exact belief (Thompson 1933; Russo, Van
// Roy, Kazerouni, Osband and Wen, "A Tutorial on Thompson Sampling", 2018).
// Each step it draws one joint state from the posterior (a utility
// hypothesis from the utility factor, a distribution for each arm from that
// arm's factor: the belief is their product) and pulls the arm that is best
// in the drawn state, ties broken uniformly at random. So it pulls each arm
// with exactly the posterior probability that the arm is best
// (ProductBelief::best_arm_probabilities). It never asks a teacher: the
// bandit literature's baseline for "learn from your own pulls alone", which
// here can learn the arms' distributions but never the items' utilities.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {
namespace {

class ThompsonPolicy : public Policy {
 public:
  explicit ThompsonPolicy(const PolicyContext& ctx) : model_(ctx.model), rng_(ctx.seed) {}

  int act(const ProductBelief& belief) override {
    const HubState drawn = belief.sample(rng_);
    values_.assign(static_cast<std::size_t>(model_.num_arms()), 0.0);
    for (int k = 0; k < model_.num_arms(); ++k) values_[static_cast<std::size_t>(k)] = model_.grid().arm_value(drawn, k);
    // The drawn state's best arms, within the belief's tie tolerance, and one of them uniformly.
    double best = values_[0];
    for (double v : values_) best = std::max(best, v);
    const double tolerance = ProductBelief::kValueTieTolerance * (1.0 + std::abs(best));
    int ties = 0;
    for (double v : values_) ties += best - v <= tolerance;
    auto pick = static_cast<int>(rng_.below(static_cast<std::uint64_t>(ties)));
    for (int k = 0; k < model_.num_arms(); ++k)
      if (best - values_[static_cast<std::size_t>(k)] <= tolerance && pick-- == 0) last_arm_ = k;
    return last_arm_;
  }

  PolicyInsight inspect() const override {
    PolicyInsight in;
    in.summary = last_arm_ < 0 ? "pulls the best arm of a world drawn from the exact belief, every step; never asks"
                               : "drew a world from the belief whose best arm is " + model_.scenario().arms[static_cast<std::size_t>(last_arm_)] +
                                     " (worth " + std::to_string(values_[static_cast<std::size_t>(last_arm_)]) + " there), and pulled it";
    return in;
  }

 private:
  const HubModel& model_;
  Rng rng_;
  std::vector<double> values_;
  int last_arm_ = -1;
};

}  // namespace

PolicyEntry thompson_policy_entry() {
  return {"thompson", "Thompson sampling: pull the best arm of a world drawn from the exact belief; never asks (Russo et al. 2018)",
          [](PolicyOptions&, const Scenario&) { return PolicyRecipe{[](const PolicyContext& ctx) { return std::make_unique<ThompsonPolicy>(ctx); }}; }};
}

}  // namespace hublab
