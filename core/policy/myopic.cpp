#include "policy/myopic.h"

#include <cmath>
#include <stdexcept>

namespace hublab {

MyopicPolicy::MyopicPolicy(const PolicyContext& ctx) : model_(ctx.model), posteriors_(ctx.model), steps_(ctx.steps) {}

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
        double p = 0.0;
        try {
          p = posteriors_.derive(1, 0, action, o);
        } catch (const std::domain_error&) {
          continue;  // an impossible item
        }
        total += p * posteriors_.greedy_value(1);
      }
      return total;
    }
    const int t_begin = model_.teacher_of(action) >= 0 ? model_.teacher_of(action) : 0;
    const int t_end = model_.teacher_of(action) >= 0 ? t_begin + 1 : model_.num_teachers();
    const double teacher_p = 1.0 / (t_end - t_begin);
    for (int t = t_begin; t < t_end; ++t)
      for (int q = 0; q < pairs; ++q)
        for (int label = 0; label < 2; ++label) {
          double p = 0.0;
          try {
            p = posteriors_.derive(1, 0, action, Observation{-1, q, label, t});
          } catch (const std::domain_error&) {
            continue;
          }
          total += teacher_p * model_.query_pair_probability(q) * p * posteriors_.greedy_value(1);
        }
    return total;
  };

  int best = 0;
  double best_q = 0.0;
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
    const double q = immediate + g * horizon * future(a);
    if (a == 0 || q > best_q) {
      best = a;
      best_q = q;
    }
  }
  return best;
}

}  // namespace hublab
