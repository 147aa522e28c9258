// The branchless search of a cumulative table against std::upper_bound, and
// the draw's frequencies against the weights.
#include "random/cumulative_draw.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace hublab;

TEST_CASE("first_above finds std::upper_bound's index, ties and zero weights included") {
  Rng rng(42);
  std::vector<std::size_t> sizes;
  for (std::size_t n = 0; n <= 70; ++n) sizes.push_back(n);
  for (std::size_t n : {127, 128, 129, 255, 256, 257, 511, 512, 1000, 4097}) sizes.push_back(n);  // the planner's large nodes
  for (const std::size_t n : sizes) {
    for (int trial = 0; trial < 40; ++trial) {
      // Running sums of weights that are often zero (ties) or small integers.
      std::vector<double> cdf;
      double total = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        total += static_cast<double>(rng.below(3));
        cdf.push_back(total);
      }
      // Targets below, at, between and above the entries.
      for (double target : {-1.0, 0.0, 0.5, total / 2.0, total - 0.5, total, total + 1.0, rng.uniform() * total}) {
        const auto expected = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
        INFO("n " << n << " target " << target);
        REQUIRE(first_above(cdf.data(), n, target) == expected);
      }
    }
  }
}

TEST_CASE("draw_cumulative draws each index with its weight's share") {
  const std::vector<double> weights{0.5, 0.0, 2.0, 1.5, 0.0, 1.0};
  std::vector<double> cdf;
  double total = 0.0;
  for (double w : weights) cdf.push_back(total += w);
  Rng rng(7);
  const int n = 100000;
  std::vector<int> counts(weights.size(), 0);
  for (int i = 0; i < n; ++i) ++counts[draw_cumulative(cdf.data(), cdf.size(), rng)];
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double p = weights[i] / total;
    INFO("index " << i);
    if (p == 0.0) {
      CHECK(counts[i] == 0);  // a zero weight is never drawn
    } else {
      // 4 binomial standard errors: fails by chance about once in 16,000 runs.
      CHECK(std::abs(counts[i] - n * p) < 4.0 * std::sqrt(n * p * (1.0 - p)));
    }
  }
}
