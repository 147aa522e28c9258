// The candidate distributions sorted by their value under each utility
// vector, in groups of ties: what ProductBelief::best_arm_probabilities
// sweeps for every utility vector.
//
// Under utility vector u, arm k's value u . d is one of the D candidates'
// values, drawn by the arm's weights; whether an arm is best depends on those
// values only through their order and ties. The order depends on the grid
// alone, not on the belief, so a caller that wants the best-arm
// probabilities every step (a trace, a session, a policy) sorts once, here,
// instead of |U| x D values each time: the sweep then costs |U| x (D K + the
// tie groups' K^2) with no sort. Hypotheses that differ only in the teachers'
// betas share a utility vector, and so one entry.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "scenario/grid.h"

namespace hublab {

// Two values are tied when they differ by at most this much, relative (the
// same value reached by different sums of rounded products).
inline constexpr double kValueTieTolerance = 1e-9;

// Sorts the candidate distributions by their value under utility vector
// `plain` (a row of grid.utilities()), ascending, into `order`, and cuts it
// into groups of tied values (each starting at its least value, within
// kValueTieTolerance of it), whose sizes go to `sizes`. Each group lists its
// members by index, so every standard library's sort gives the same result.
// `values` is scratch.
void sort_into_tie_groups(const HypothesisGrid& grid, std::size_t plain, Eigen::VectorXd& values, std::vector<std::uint32_t>& order,
                          std::vector<std::uint32_t>& sizes);

class ValueOrder {
 public:
  // The distributions' order and tie groups under every utility vector (time
  // |U| D log D once). Needs grid.num_distributions() <= 65,535 (fits()).
  explicit ValueOrder(const HypothesisGrid& grid);

  // The bytes one takes at most: 2 per distribution and per tie group of each
  // utility vector, and 8 per utility vector; infinite when it cannot be built.
  static double memory_bytes(const HypothesisGrid& grid);
  static double memory_bytes(const GridCounts& grid);
  // What a caller with `budget_bytes` keeps for one (memory_bytes, or 0 when
  // it does not fit), known before the grid is built.
  static double kept_bytes(const GridCounts& grid, double budget_bytes) {
    const double bytes = memory_bytes(grid);
    return bytes <= budget_bytes ? bytes : 0.0;
  }
  // Whether a caller with `budget_bytes` for it should keep one.
  static bool fits(const HypothesisGrid& grid, double budget_bytes) { return memory_bytes(grid) <= budget_bytes; }
  // The budget the trace, the session and the policies that keep one give it.
  static constexpr double kDefaultBudgetBytes = 64.0 * 1024 * 1024;
  // The grid's order when it fits `budget_bytes`, else null (the callers then sort per call).
  static std::unique_ptr<const ValueOrder> keep(const HypothesisGrid& grid, double budget_bytes = kDefaultBudgetBytes) {
    return fits(grid, budget_bytes) ? std::make_unique<const ValueOrder>(grid) : nullptr;
  }

  std::size_t num_utility_vectors() const { return group_begin_.size() - 1; }
  // Utility vector `plain`'s distributions in ascending value, and its groups' sizes in that order.
  std::span<const std::uint16_t> order(std::size_t plain) const { return {order_.data() + plain * distributions_, distributions_}; }
  std::span<const std::uint16_t> group_sizes(std::size_t plain) const {
    return {sizes_.data() + group_begin_[plain], group_begin_[plain + 1] - group_begin_[plain]};
  }
  // The tie groups of every utility vector together (at most |U| x D).
  std::size_t num_groups() const { return sizes_.size(); }

 private:
  std::size_t distributions_ = 0;
  std::vector<std::uint16_t> order_;        // [plain][position]
  std::vector<std::uint16_t> sizes_;        // every utility vector's group sizes, one after another
  std::vector<std::size_t> group_begin_;    // [plain]: where its sizes start; one more entry at the end
};

}  // namespace hublab
