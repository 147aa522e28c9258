// A cumulative table with a guide (Chen and Asau's "index table" or cutpoint
// method, 1974): draws of a fixed distribution that are drawn from many times
// (ATS's root belief, one state per tree query) in about one probe instead
// of a search, with exactly draw_cumulative's index for the same uniform
// draw, so traces do not change.
//
// The total is cut into as many equal buckets as there are entries; bucket j
// remembers the first index that a target in it can have. A draw looks its
// target's bucket up and steps forward past the entries <= target. Whatever
// the weights, a target lands in a bucket with probability 1/m, so the steps
// average at most (entries + buckets) / buckets = 2, with no chain of probes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "random/cumulative_draw.h"
#include "random/rng.h"

namespace hublab {

class GuidedCumulative {
 public:
  // The running sum of `weights` (non-negative, as draw_cumulative's) and its guide.
  void assign(std::span<const double> weights) {
    cdf_.clear();
    append_running_sum(weights, cdf_);
    const std::size_t n = cdf_.size();
    guide_.assign(n, 0);
    const double total = n == 0 ? 0.0 : cdf_.back();
    scale_ = total > 0.0 ? static_cast<double>(n) / total : 0.0;
    // guide_[j]: the first index whose entry exceeds bucket j's lower edge,
    // j / scale_, found in one merge pass (edges and entries both increase).
    // Even weights put every entry at an edge, give or take rounding, so that
    // whether a bucket's draws need a step would be a coin toss per bucket (a
    // mispredicted branch, on ATS's prior). So an entry within a billionth of
    // a bucket above its edge counts as below it: such a bucket's guide is
    // one past it, and the few targets below that entry fall to draw()'s check
    // and a full search (exact either way).
    const double slack = scale_ > 0.0 ? 1e-9 / scale_ : 0.0;
    std::size_t i = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double edge = scale_ > 0.0 ? static_cast<double>(j) / scale_ : 0.0;
      while (i < n && cdf_[i] <= edge + slack) ++i;
      guide_[j] = static_cast<std::uint32_t>(i);
    }
  }

  // draw_cumulative(cdf().data(), size(), rng): one uniform draw. Needs size() >= 1.
  std::size_t draw(Rng& rng) const {
    const std::size_t n = cdf_.size();
    const double target = rng.uniform() * cdf_[n - 1];
    // target * scale_ is in [0, n]: a signed conversion (one instruction; an unsigned one is a branchy sequence).
    const std::size_t bucket = std::min(static_cast<std::size_t>(static_cast<std::int64_t>(target * scale_)), n - 1);
    std::size_t i = guide_[bucket];
    // Every entry before the guide's must be <= target: a target just above its
    // bucket's edge may be below the guide's slack (or, in principle, rounding
    // at the edge), and then the whole table is searched.
    if (i > 0 && cdf_[i - 1] > target) {
      i = first_above(cdf_.data(), n, target);
    } else {
      // A loop, not steps without a branch: with a concentrated belief (most
      // of an episode) its exit is predicted, and the draw does not wait on
      // the loads; branchless steps made whole episodes 5% slower.
      while (i < n && cdf_[i] <= target) ++i;
    }
    return i < n ? i : n - 1;
  }

  std::size_t size() const { return cdf_.size(); }
  const std::vector<double>& cdf() const { return cdf_; }

 private:
  std::vector<double> cdf_;
  std::vector<std::uint32_t> guide_;  // per bucket, the first index a target in it can have
  double scale_ = 0.0;                // buckets per unit of weight
};

}  // namespace hublab
