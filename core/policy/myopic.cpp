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
  const int after = std::max(0, steps_ - step_ - 1);  // steps left after this one
  const double horizon = g == 1.0 ? after : (1.0 - std::pow(g, after)) / (1.0 - g);
  const auto& sc = model_.scenario();
  const int pairs = static_cast<int>(sc.query_profile.size());

  // sum_o P(o) V(b_o) over the observations of `action`; `teacher_p` weights a
  // teacher (1 under specific selection, 1/M under general).
  auto future = [&](int action) {
    double total = 0.0;
    if (model_.is_arm(action)) {
      for (int i = 0; i < model_.grid().num_items(); ++i) {
        const Observation o{i, -1, -1, -1};
        const double p = posteriors_.try_derive(1, 0, action, o);
        if (p > 0.0) total += p * posteriors_.greedy_value(1);
      }
      return total;
    }
    const int t_begin = model_.teacher_of(action) >= 0 ? model_.teacher_of(action) : 0;
    const int t_end = model_.teacher_of(action) >= 0 ? t_begin + 1 : model_.num_teachers();
    const double teacher_p = 1.0 / (t_end - t_begin);
    for (int t = t_begin; t < t_end; ++t)
      for (int q = 0; q < pairs; ++q)
        for (int label = 0; label < 2; ++label) {
          const double p = posteriors_.try_derive(1, 0, action, Observation{-1, q, label, t});
          if (p > 0.0) total += teacher_p * model_.query_pair_probability(q) * p * posteriors_.greedy_value(1);
        }
    return total;
  };

  q_.assign(static_cast<std::size_t>(model_.num_actions()), 0.0);
  for (int a = 0; a < model_.num_actions(); ++a) {
    double immediate;
    if (model_.is_arm(a)) {
      immediate = posteriors_.arm_values(0)[a];
    } else {
      double cost = 0.0;
      if (model_.teacher_of(a) >= 0) cost = sc.teachers[static_cast<std::size_t>(model_.teacher_of(a))].cost;
      else
        for (const auto& t : sc.teachers) cost += t.cost / model_.num_teachers();
      immediate = 0.0 - cost;
    }
    q_[static_cast<std::size_t>(a)] = immediate + g * horizon * future(a);
  }
  // Ties (to rounding) are broken uniformly at random: the order of the arms
  // must not matter (in the paper's tasks the first arm is always the best).
  const double best = *std::max_element(q_.begin(), q_.end());
  const double tolerance = 1e-9 * std::max(1.0, std::abs(best));
  int ties = 0;
  for (double q : q_) ties += q >= best - tolerance;
  auto pick = static_cast<int>(rng_.below(static_cast<std::uint64_t>(ties)));
  for (int a = 0; a < model_.num_actions(); ++a)
    if (q_[static_cast<std::size_t>(a)] >= best - tolerance && pick-- == 0) return a;
  return 0;
}

}  // namespace hublab
