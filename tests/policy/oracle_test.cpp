#include <catch2/catch.hpp>

#include "experiment/episode.h"
#include "scenario/presets.h"
#include "scenario/task_select.h"

using namespace hublab;

TEST_CASE("the oracle takes the best action given the true state, a query when every arm is worth less") {
  const Scenario sc = load_preset("paper-recommendation");
  const PolicyFactory oracle(parse_policy_spec("oracle"), sc);
  const auto model = std::make_shared<const HubModel>(sc, Selection::Specific);
  const HypothesisGrid& grid = model->grid();

  SECTION("state 3: every arm yields Theory, worth -2; the cheapest query costs nothing") {
    const Task task = select_tasks(sc, {"3"}).front();
    const HubState s = grid.state_of(task, "task");
    for (int k = 0; k < model->num_arms(); ++k) CHECK(grid.arm_value(s, k) < 0.0);
    double cheapest = 1e300;
    for (int a = model->num_arms(); a < model->num_actions(); ++a) cheapest = std::min(cheapest, model->query_cost(a));
    REQUIRE(cheapest == 0.0);
    const EpisodeRecord rec = run_episode(oracle, model, task, 1, 0, 100);
    for (int code : rec.codes) CHECK(code >= model->num_arms());  // always a free query
    CHECK(rec.sampled_discounted == 0.0);                           // the best possible: every pull loses 2
  }
  SECTION("the paper's tasks: the truly best arm, every step") {
    for (const Task& task : sc.tasks) {
      const HubState s = grid.state_of(task, "task");
      const EpisodeRecord rec = run_episode(oracle, model, task, 1, 0, 50);
      for (int code : rec.codes) CHECK(code == grid.best_arm(s));
    }
  }
}
