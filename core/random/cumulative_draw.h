// Draws an index from a running sum of weights (a cumulative table), the way
// the planner's particle beliefs and the HUB planning model's tables do.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "random/rng.h"

namespace hublab {

// The first index i in [0, n) with cdf[i] > target, or n if there is none:
// std::upper_bound's answer on a non-decreasing cdf, found by halving without
// branches (the comparison picks the half by a conditional move), because
// the planner's draws land at unpredictable places and a mispredicted branch
// per halving cost more than the search itself.
inline std::size_t first_above(const double* cdf, std::size_t n, double target) {
  if (n == 0) return 0;
  const double* base = cdf;
  while (n > 1) {  // the answer lies in [base, base + n]
    const std::size_t half = n / 2;
    base = base[half] <= target ? base + half : base;
    n -= half;
  }
  return static_cast<std::size_t>(base - cdf) + (*base <= target ? 1 : 0);
}

// Appends the running sum of `weights` to `out` (a cumulative table for
// draw_cumulative; several tables may share one vector).
inline void append_running_sum(std::span<const double> weights, std::vector<double>& out) {
  double sum = 0.0;
  for (double w : weights) out.push_back(sum += w);
}

// An index in [0, n), n >= 1, drawn with probability (cdf[i] - cdf[i - 1]) /
// cdf[n - 1]: one uniform draw; rounding that puts the target at the total
// gives the last index.
inline std::size_t draw_cumulative(const double* cdf, std::size_t n, Rng& rng) {
  const double target = rng.uniform() * cdf[n - 1];
  const std::size_t i = first_above(cdf, n, target);
  return i < n ? i : n - 1;
}

}  // namespace hublab
