// Draws an index from a running sum of weights (a cumulative table), the way
// the planner's particle beliefs and the HUB planning model's tables do.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "random/rng.h"

namespace hublab {

// Tables up to this many entries are counted whole (see first_above).
inline constexpr std::size_t kCountedEntries = 8;

// The first index i in [0, n) with cdf[i] > target, or n if there is none:
// std::upper_bound's answer on a non-decreasing cdf. The planner's draws land
// at unpredictable places, so a branch per step would be mispredicted half
// the time; and a branchless halving is one long chain of dependent loads
// (each probe's address waits for the last comparison), which was a fifth of
// an ATS search. So each step probes three quarter points at once (three
// independent loads; the comparisons, true for a prefix of them, count how
// many quarters to skip), halving the chain's length, and the last few
// entries are counted.
inline std::size_t first_above(const double* cdf, std::size_t n, double target) {
  // A short table (an arm's few items, a node with few particles) is counted
  // whole: independent comparisons, no chain at all. Measured with each
  // search waiting on the last, as a tree's descent does: counting 6 or 8
  // entries took 0.61-0.65 of the time of the probes below, 2 or 3 entries
  // 0.93; probing eighths instead of quarters was faster alone (0.7-0.77 from
  // 27 entries up) but slower in a search (1.04: more cache lines per draw).
  if (n <= kCountedEntries) {
    std::size_t below = 0;
    for (std::size_t i = 0; i < n; ++i) below += static_cast<std::size_t>(cdf[i] <= target);
    return below;
  }
  const double* base = cdf;  // every entry before base is <= target; every entry from base + n on is > target
  while (n >= 4) {
    const std::size_t q = n / 4;
    const std::size_t skip = static_cast<std::size_t>(base[q] <= target) + static_cast<std::size_t>(base[2 * q] <= target) +
                             static_cast<std::size_t>(base[3 * q] <= target);
    base += skip * q;
    n -= 3 * q;  // >= q: covers the quarter the answer lies in, or the rest after the last probe
  }
  // 1 <= n <= 3 entries left: count them without a loop (its trip count would be a
  // mispredicted branch), reading the last one in place of those past it.
  const std::size_t last = n - 1;
  const std::size_t below = static_cast<std::size_t>(base[0] <= target) + static_cast<std::size_t>((n > 1) & (base[std::min<std::size_t>(1, last)] <= target)) +
                            static_cast<std::size_t>((n > 2) & (base[std::min<std::size_t>(2, last)] <= target));
  return static_cast<std::size_t>(base - cdf) + below;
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
