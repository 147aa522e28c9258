#include "scenario/grid.h"

#include <catch2/catch.hpp>

#include "scenario/scenario_error.h"
#include "support/small_scenarios.h"

using namespace hublab;

TEST_CASE("simplex_grid enumerates in the paper's order") {
  const auto g = simplex_grid(3, 2);
  const std::vector<std::vector<double>> paper = {{0, 0, 1}, {0, .5, .5}, {0, 1, 0}, {.5, 0, .5}, {.5, .5, 0}, {1, 0, 0}};
  CHECK(g == paper);
  CHECK(simplex_grid_size(3, 2) == 6.0);
  CHECK(simplex_grid(6, 4).size() == 126);
  CHECK(simplex_grid_size(6, 4) == 126.0);
  CHECK(simplex_grid(2, 4).size() == 5);
}

TEST_CASE("utility vectors: mixed radix - first item fastest") {
  const Scenario sc = testing::irregular_scenario();
  const HypothesisGrid grid(sc);
  REQUIRE(grid.num_utility_vectors() == 12);
  // Index 1 raises item a to its second level; index 2 raises item b.
  CHECK(grid.utilities()(0, 0) == -1);
  CHECK(grid.utilities()(1, 0) == 2);
  CHECK(grid.utilities()(2, 1) == 1);
  CHECK(grid.utilities()(6, 2) == 3);
  CHECK(grid.find_utility({2, 4, 3}) == 11u);
  CHECK_FALSE(grid.find_utility({2, 5, 3}).has_value());
  CHECK(grid.find_distribution({0.5, 0.5, 0}) == 4u);
  CHECK_FALSE(grid.find_distribution({0.25, 0.25, 0.5}).has_value());
}

TEST_CASE("state_of rejects a task off the grid - naming the field") {
  const Scenario sc = testing::irregular_scenario();
  const HypothesisGrid grid(sc);
  Task t = sc.tasks[0];
  t.utility[1] = 2.0;
  CHECK_THROWS_WITH(grid.state_of(t, "truth"), Catch::Contains("truth.utility"));
  t = sc.tasks[0];
  t.arms[1] = {0.3, 0.3, 0.4};
  CHECK_THROWS_WITH(grid.state_of(t, "truth"), Catch::Contains("truth.arms[1]"));
}

TEST_CASE("state_from_index wraps around the joint size and round-trips through task_of") {
  const Scenario sc = testing::irregular_scenario();
  const HypothesisGrid grid(sc);
  const double joint = grid.joint_size();
  REQUIRE(joint == 12.0 * 6 * 6);
  const HubState s = grid.state_from_index(1 + 5 + 12 * (3 + 6 * 2));
  CHECK(s.utility == 5u);
  CHECK(s.arms == std::vector<std::uint32_t>{3, 2});
  CHECK(grid.state_from_index(1 + 5 + 12 * (3 + 6 * 2) + 432) == s);
  CHECK(grid.state_of(grid.task_of(s, "x")) == s);
  CHECK_THROWS_AS(grid.state_from_index(0), ScenarioError);
  // state_index is its inverse on 1 .. joint size, the hand-computed index above included.
  CHECK(grid.state_index(s) == 1 + 5 + 12 * (3 + 6 * 2));
  for (std::uint64_t i = 1; i <= 432; ++i) CHECK(grid.state_index(grid.state_from_index(i)) == i);
}

TEST_CASE("arm values and the best arm") {
  const Scenario sc = testing::irregular_scenario();
  const HypothesisGrid grid(sc);
  const HubState s = grid.state_of(sc.tasks[0]);  // u = (2, 1, 0.5)
  CHECK(grid.arm_value(s, 0) == Approx(1.25));  // (0.5, 0, 0.5)
  CHECK(grid.arm_value(s, 1) == Approx(1.0));   // (0, 1, 0)
  CHECK(grid.best_arm(s) == 0);
}

TEST_CASE("unknown betas: hypotheses are the utility vectors times the candidates, items' levels first") {
  const Scenario sc = testing::hidden_beta_scenario();
  const HypothesisGrid grid(sc);
  // 12 utility vectors, t1 of 3 candidates (place value 12), t2 known, t0 of 2 candidates (place value 36).
  REQUIRE(grid.num_utility_vectors() == 72);
  CHECK(grid.num_beta_profiles() == 6);
  CHECK(grid.has_unknown_betas());
  CHECK_FALSE(HypothesisGrid(testing::irregular_scenario()).has_unknown_betas());
  CHECK(grid.joint_size() == 72.0 * 6 * 6);
  const std::size_t h = 5 + 12 * (2 + 3 * 1);  // utility vector 5, t1's beta 3, t0's beta 5
  for (int i = 0; i < 3; ++i) CHECK(grid.utilities()(static_cast<Eigen::Index>(h), i) == grid.utilities()(5, i));
  CHECK(grid.level_of(h, 1) == grid.level_of(5, 1));
  CHECK(grid.teacher_beta(h, 0) == 3.0);
  CHECK(grid.teacher_beta(h, 1) == 2.0);
  CHECK(grid.teacher_beta(h, 2) == 5.0);
  CHECK(grid.beta_level_of(h, 0) == 2);
  CHECK(grid.beta_level_of(h, 1) == 0);
  CHECK(grid.beta_level_of(h, 2) == 1);
  // A task's state carries the teachers' true betas (t1: 0.7, t0: 0); the paper's decoding too.
  const HubState truth = grid.state_of(sc.tasks[0]);
  CHECK(grid.teacher_beta(truth.utility, 0) == 0.7);
  CHECK(grid.teacher_beta(truth.utility, 2) == 0.0);
  CHECK(truth.utility == *HypothesisGrid(testing::irregular_scenario()).find_utility(sc.tasks[0].utility) + 12u * 1u);
  const HubState s = grid.state_from_index(1 + 5 + 12 * (3 + 6 * 2));
  CHECK(s.utility == 5u + 12u);
  CHECK(grid.state_of(grid.task_of(s, "x")) == s);
  CHECK(grid.state_index(s) == 1 + 5 + 12 * (3 + 6 * 2));  // the betas are no digit of the index
}
