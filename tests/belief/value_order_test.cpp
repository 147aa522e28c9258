#include "belief/value_order.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "belief/product_belief.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// Checks ValueOrder's groups of one grid against its definition: values
// ascending, each group from its least value within the tolerance, members by
// index, and the next group's first value beyond it.
void check_groups(const HypothesisGrid& g) {
  const ValueOrder order(g);
  REQUIRE(order.num_utility_vectors() == g.num_plain_utility_vectors());
  const auto value = [&](std::size_t p, std::size_t d) {
    return g.utilities().row(static_cast<Eigen::Index>(p)).dot(g.distributions().row(static_cast<Eigen::Index>(d)));
  };
  for (std::size_t p = 0; p < g.num_plain_utility_vectors(); ++p) {
    const auto o = order.order(p);
    const auto sizes = order.group_sizes(p);
    REQUIRE(o.size() == g.num_distributions());
    std::vector<bool> seen(o.size(), false);
    for (const auto d : o) seen[d] = true;
    CHECK(std::count(seen.begin(), seen.end(), true) == static_cast<long>(o.size()));  // a permutation
    std::size_t at = 0;
    for (const auto size : sizes) {
      REQUIRE(size >= 1);
      const double v0 = value(p, o[at]);
      const double tolerance = kValueTieTolerance * (1.0 + std::abs(v0));
      for (std::size_t i = at; i < at + size; ++i) {
        CHECK(value(p, o[i]) - v0 <= tolerance);
        CHECK(value(p, o[i]) >= v0 - tolerance);
        if (i > at) CHECK(o[i] > o[i - 1]);  // members by index
      }
      at += size;
      if (at < o.size()) CHECK(value(p, o[at]) - v0 > tolerance);  // the next group starts past it
    }
    CHECK(at == o.size());
  }
}

}  // namespace

TEST_CASE("the value order sorts every utility vector's distributions into tie groups") {
  // A coarse grid: many exact ties (value 1 reached by several distributions).
  const Scenario coarse = parse_scenario(R"({
    "items": ["a", "b", "c"], "arms": ["w", "x"],
    "teachers": [{"beta": 1.0, "beta_candidates": [0, 1]}],
    "grid": {"utility_levels": [[0, 1], [0, 1, 2], [1, 2]], "arm_resolution": 2}
  })");
  const HypothesisGrid coarse_grid(coarse);
  // Hidden betas double the hypotheses, not the utility vectors the order holds.
  CHECK(coarse_grid.num_utility_vectors() == 2 * coarse_grid.num_plain_utility_vectors());
  check_groups(coarse_grid);
  check_groups(HypothesisGrid(testing::irregular_scenario()));
  // Its bound holds the bytes it keeps: 2 per order entry and per group size, and a start per vector;
  // the bound from the scenario's counts (before the grid is built) is the same.
  const ValueOrder order(coarse_grid);
  double kept = 8.0 * static_cast<double>(order.num_utility_vectors() + 1);
  for (std::size_t p = 0; p < order.num_utility_vectors(); ++p) kept += 2.0 * static_cast<double>(order.order(p).size() + order.group_sizes(p).size());
  CHECK(kept <= ValueOrder::memory_bytes(coarse_grid) + 8.0);
  CHECK(ValueOrder::memory_bytes(grid_counts(coarse)) == ValueOrder::memory_bytes(coarse_grid));
  CHECK(ValueOrder::kept_bytes(grid_counts(coarse), 1.0) == 0.0);  // over budget: not kept, so nothing counted
  CHECK(ValueOrder::keep(coarse_grid, 1.0) == nullptr);
  CHECK(ValueOrder::keep(coarse_grid) != nullptr);
}

TEST_CASE("a trace's best-arm work is counted from the tie groups the order holds") {
  // Three items at levels {0, 1}, arms at resolution 1 (each distribution one item): under
  // u = (0,0,0) and (1,1,1) the three distributions tie (1 group each), under the six others two
  // of them tie (2 groups each): 14 groups in all, counted by hand.
  const Scenario point_masses = parse_scenario(R"({
    "items": ["a", "b", "c"], "arms": ["x", "y"],
    "teachers": [{"beta": 1.0}],
    "grid": {"utility_levels": [0, 1], "arm_resolution": 1}
  })");
  const HypothesisGrid grid(point_masses);
  REQUIRE(grid.num_plain_utility_vectors() == 8);
  REQUIRE(grid.num_distributions() == 3);
  const ValueOrder order(grid);
  CHECK(order.num_groups() == 14);
  // |U| D K + G K^2 with the order (K = 2 arms), the worst case |U| D K^2 without.
  CHECK(ProductBelief::best_arm_probabilities_work(grid, &order) == 8 * 3 * 2 + 14 * 4);
  CHECK(ProductBelief::best_arm_probabilities_work(grid) == 8 * 3 * 4);
}

TEST_CASE("a grid of more than 65,535 distributions has no value order") {
  // 10 items at resolution 10: C(19, 9) = 92,378 distributions.
  const Scenario wide = parse_scenario(R"({
    "items": ["a", "b", "c", "d", "e", "f", "g", "h", "i", "j"], "arms": ["w"],
    "teachers": [{"beta": 1.0}],
    "grid": {"utility_levels": [0, 1], "arm_resolution": 10}
  })");
  const HypothesisGrid g(wide);
  REQUIRE(g.num_distributions() == 92378);
  CHECK(std::isinf(ValueOrder::memory_bytes(g)));
  CHECK_FALSE(ValueOrder::fits(g, 1e18));
  CHECK_THROWS_AS(ValueOrder(g), std::invalid_argument);
}
