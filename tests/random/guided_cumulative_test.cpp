// The guided table against draw_cumulative: the same index for the same
// uniform draw, on weights that make the guide's buckets lopsided.
#include "random/guided_cumulative.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace hublab;

namespace {

// Draws `draws` times from both, each from its own copy of one generator.
void check_same_draws(const std::vector<double>& weights, int draws) {
  GuidedCumulative guided;
  guided.assign(weights);
  std::vector<double> cdf;
  append_running_sum(weights, cdf);
  REQUIRE(guided.cdf() == cdf);
  Rng a(99), b(99);
  for (int k = 0; k < draws; ++k) REQUIRE(guided.draw(a) == draw_cumulative(cdf.data(), cdf.size(), b));
}

}  // namespace

TEST_CASE("a guided table draws draw_cumulative's index for the same uniform") {
  Rng rng(5);
  for (std::size_t n : {1, 2, 3, 5, 6, 8, 27, 64, 100, 1000}) {
    INFO("n " << n);
    std::vector<double> weights(n);
    SECTION("small integers, zeros (ties) included") {
      for (double& w : weights) w = static_cast<double>(rng.below(3));
      if (n > 0) weights[n - 1] += 1.0;  // a positive total
      check_same_draws(weights, 2000);
    }
    SECTION("a posterior concentrated on one entry, the rest nearly zero") {
      for (double& w : weights) w = 1e-12 * rng.uniform();
      weights[n / 2] = 1.0;
      check_same_draws(weights, 2000);
    }
    SECTION("weights spread over many orders of magnitude") {
      for (double& w : weights) w = std::exp(-40.0 * rng.uniform());
      check_same_draws(weights, 2000);
    }
    SECTION("even weights: every entry at a bucket's edge, give or take rounding") {
      for (double& w : weights) w = 1.0 / static_cast<double>(n);
      check_same_draws(weights, 5000);
      for (double& w : weights) w = 1.0;
      check_same_draws(weights, 5000);
    }
    SECTION("all zero: the last index, as draw_cumulative") {
      check_same_draws(std::vector<double>(n, 0.0), 50);
    }
  }
}

TEST_CASE("a guided table reassigned to new weights draws from them") {
  GuidedCumulative guided;
  guided.assign(std::vector<double>{1.0, 1.0, 1.0, 1.0});
  guided.assign(std::vector<double>{0.0, 0.0, 5.0});
  Rng rng(3);
  for (int k = 0; k < 100; ++k) REQUIRE(guided.draw(rng) == 2);
}
