#include "belief/belief_summary.h"

#include <algorithm>
#include <cmath>

namespace hublab {

BeliefSummary summarize_belief(const ProductBelief& b, const ValueOrder* order, const ParallelFor& parallel) {
  const auto& grid = b.model().grid();
  BeliefSummary s;
  s.entropy = b.entropy();
  s.best_arm = b.best_arm();
  s.mean_utility = b.mean_utility();
  s.utility_sd.resize(grid.num_items());
  for (int i = 0; i < grid.num_items(); ++i) {
    s.item_marginals.push_back(b.item_marginal(i));
    double second = 0.0;
    const auto& levels = grid.levels(i);
    for (std::size_t l = 0; l < levels.size(); ++l) second += s.item_marginals.back()[static_cast<Eigen::Index>(l)] * levels[l] * levels[l];
    s.utility_sd[i] = std::sqrt(std::max(0.0, second - s.mean_utility[i] * s.mean_utility[i]));
  }
  s.arm_value_mean.resize(grid.num_arms());
  s.arm_value_sd.resize(grid.num_arms());
  const Eigen::MatrixXd second = b.utility_second_moment();  // once, not once per arm
  for (int k = 0; k < grid.num_arms(); ++k) {
    s.arm_value_mean[k] = b.arm_value_mean(k);
    s.arm_value_sd[k] = b.arm_value_sd(k, second);
  }
  s.arm_best_probability = b.best_arm_probabilities(order, parallel);
  return s;
}

}  // namespace hublab
