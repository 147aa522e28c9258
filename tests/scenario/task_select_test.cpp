#include "scenario/task_select.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "scenario/grid.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/validate.h"

using namespace hublab;

namespace {

// Two items, levels {0, 1} and {0, 1, 2}, two arms over the grid's 3
// distributions (resolution 2 has 3 points on the 2-item simplex): 6 utility
// vectors x 3^2 = 54 states. Item 0's level 1 has prior 3/4; arm 1 never has
// distribution 0.
Scenario weighted_scenario() {
  Scenario sc;
  sc.name = "weighted";
  sc.items = {"a", "b"};
  sc.arms = {"x", "y"};
  sc.teachers = {Teacher{"t", 1.0, 0.1, {}, {}}};
  sc.utility_levels = {{0.0, 1.0}, {0.0, 1.0, 2.0}};
  sc.arm_resolution = 2;
  sc.arm_distributions = {{0.0, 1.0}, {0.5, 0.5}, {1.0, 0.0}};
  sc.query_profile = {{0, 1, 1.0}, {1, 0, 1.0}};
  sc.prior.utility = {{1.0, 3.0}, {1.0, 1.0, 1.0}};
  sc.prior.arms = {{1.0, 1.0, 1.0}, {0.0, 1.0, 1.0}};
  return sc;
}

}  // namespace

TEST_CASE("prior:N draws N distinct tasks, named by the state index that reproduces each") {
  const Scenario sc = load_preset("paper-recommendation");
  const HypothesisGrid grid(sc);
  const auto tasks = select_tasks(sc, {"prior:40"}, 7);
  REQUIRE(tasks.size() == 40);
  std::set<std::string> names;
  for (const auto& t : tasks) {
    names.insert(t.name);
    const auto again = select_tasks(sc, {t.name}).front();  // the index alone gives the same task
    CHECK(again.utility == t.utility);
    CHECK(again.arms == t.arms);
    CHECK(std::stoull(t.name) >= 1);
    CHECK(std::stoull(t.name) <= static_cast<std::uint64_t>(grid.joint_size()));
  }
  CHECK(names.size() == 40);
  // The seed fixes the draws; another seed draws others.
  CHECK(select_tasks(sc, {"prior:40"}, 7).front().name == tasks.front().name);
  std::set<std::string> other;
  for (const auto& t : select_tasks(sc, {"prior:40"}, 8)) other.insert(t.name);
  CHECK(other != names);
  // A shorter draw is the start of a longer one: prior:10 then prior:40 only adds tasks.
  const auto ten = select_tasks(sc, {"prior:10"}, 7);
  for (std::size_t i = 0; i < ten.size(); ++i) CHECK(ten[i].name == tasks[i].name);
  // Mixed with named tasks; a state named twice is refused as any duplicate is.
  CHECK(select_tasks(sc, {"all", "prior:3"}, 7).size() == 23);
  CHECK_THROWS_WITH(select_tasks(sc, {tasks.front().name, "prior:40"}, 7), Catch::Contains("twice"));
}

TEST_CASE("prior:N follows the prior's weights") {
  const Scenario sc = weighted_scenario();
  REQUIRE_NOTHROW(validate_scenario(sc));
  const HypothesisGrid grid(sc);
  // One draw per seed, so the draws are independent: item 0 at level 1 with
  // probability 3/4, arm 1 never on distribution 0, arm 0 on each of the three
  // with probability 1/3. Tolerance: 4 standard errors of a proportion.
  const int n = 4000;
  int high = 0, arm0_first = 0, arm1_first = 0;
  for (int seed = 0; seed < n; ++seed) {
    const auto state = grid.state_of(select_tasks(sc, {"prior:1"}, static_cast<std::uint64_t>(seed)).front());
    high += grid.level_of(state.utility, 0) == 1;
    arm0_first += state.arms[0] == 0;
    arm1_first += state.arms[1] == 0;
  }
  const auto within = [n](int count, double p) { return std::abs(count / static_cast<double>(n) - p) < 4.0 * std::sqrt(p * (1 - p) / n); };
  CHECK(within(high, 0.75));
  CHECK(within(arm0_first, 1.0 / 3.0));
  CHECK(arm1_first == 0);
  // 2 x 3 utility vectors x 3 x 2 arm distributions of positive prior: 36 states, all of them drawable.
  CHECK(select_tasks(sc, {"prior:36"}, 1).size() == 36);
  CHECK_THROWS_WITH(select_tasks(sc, {"prior:37"}, 1), Catch::Contains("36 states"));
}

TEST_CASE("prior:N draws the same tasks whether or not the betas are hidden") {
  // A hidden beta multiplies the utility hypotheses but is no digit of a state
  // index: the draws, their names and their worlds are the known-beta ones.
  const Scenario known = weighted_scenario();
  Scenario hidden = known;
  hidden.teachers[0].beta_candidates = {0.5, 1.0, 4.0};
  REQUIRE_NOTHROW(validate_scenario(hidden));
  REQUIRE(HypothesisGrid(hidden).num_beta_profiles() == 3);
  const auto a = select_tasks(known, {"prior:20"}, 3);
  const auto b = select_tasks(hidden, {"prior:20"}, 3);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].utility == b[i].utility);
    CHECK(a[i].arms == b[i].arms);
  }
  // The last index names the largest state: every utility digit and arm digit at its top.
  const HypothesisGrid grid(hidden);
  const Task top = select_tasks(hidden, {"54"}).front();
  CHECK(top.utility == std::vector<double>{1.0, 2.0});
  CHECK(top.arms == std::vector<std::vector<double>>{{1.0, 0.0}, {1.0, 0.0}});
  CHECK(grid.teacher_beta(grid.state_of(top).utility, 0) == 1.0);  // the world's beta is the teacher's true one
}

TEST_CASE("prior:N refuses counts that are not from 1 to a million") {
  const Scenario sc = load_preset("paper-recommendation");
  for (const std::string bad : {"prior:", "prior:0", "prior:-1", "prior:1e3", "prior:1000001", "prior:x"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(select_tasks(sc, {bad}), Catch::Contains("expected prior:N"));
  }
}
