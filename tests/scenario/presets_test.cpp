#include "scenario/presets.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/grid.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/task_select.h"

using namespace hublab;

namespace {

// PROTOCOL.md section 1, typed in by hand: task id, u, d1, d2, d3.
struct PaperTask {
  int id;
  std::vector<double> u;
  std::vector<std::vector<double>> d;
};
const std::vector<PaperTask> kProtocolTable = {
    {1217, {3, -2, -2}, {{.5, 0, .5}, {0, .5, .5}, {0, .5, .5}}}, {1226, {3, -2, 3}, {{.5, 0, .5}, {0, .5, .5}, {0, .5, .5}}},
    {1235, {3, -2, 8}, {{.5, 0, .5}, {0, .5, .5}, {0, .5, .5}}},  {1245, {8, -2, -2}, {{.5, .5, 0}, {0, .5, .5}, {0, .5, .5}}},
    {4586, {3, 3, 8}, {{0, .5, .5}, {.5, .5, 0}, {.5, .5, 0}}},   {4589, {3, 8, 8}, {{0, .5, .5}, {.5, .5, 0}, {.5, .5, 0}}},
    {4629, {8, -2, 3}, {{.5, 0, .5}, {.5, .5, 0}, {.5, .5, 0}}},  {4638, {8, -2, 8}, {{.5, 0, .5}, {.5, .5, 0}, {.5, .5, 0}}},
    {4641, {8, 3, 8}, {{.5, 0, .5}, {.5, .5, 0}, {.5, .5, 0}}},   {1572, {8, 3, -2}, {{.5, .5, 0}, {.5, 0, .5}, {0, .5, .5}}},
    {1712, {3, -2, 3}, {{.5, 0, .5}, {.5, .5, 0}, {0, .5, .5}}},  {3191, {3, 3, -2}, {{.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}}},
    {3204, {8, 8, 3}, {{.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}}},   {3437, {3, 8, -2}, {{0, .5, .5}, {.5, 0, .5}, {.5, 0, .5}}},
    {3446, {3, 8, 3}, {{0, .5, .5}, {.5, 0, .5}, {.5, 0, .5}}},   {3514, {-2, 3, -2}, {{.5, .5, 0}, {.5, 0, .5}, {.5, 0, .5}}},
    {3526, {-2, 8, 3}, {{.5, .5, 0}, {.5, 0, .5}, {.5, 0, .5}}},  {3616, {-2, 8, 8}, {{0, .5, .5}, {.5, .5, 0}, {.5, 0, .5}}},
    {4151, {3, -2, 8}, {{.5, 0, .5}, {0, .5, .5}, {.5, .5, 0}}},  {4426, {-2, 8, 8}, {{0, .5, .5}, {.5, 0, .5}, {.5, .5, 0}}},
};

}  // namespace

TEST_CASE("paper-recommendation decodes its 20 tasks exactly as PROTOCOL.md's table") {
  const Scenario sc = load_preset("paper-recommendation");
  REQUIRE(sc.tasks.size() == 20);
  const HypothesisGrid grid(sc);
  CHECK(grid.num_utility_vectors() == 27);
  CHECK(grid.joint_size() == 5832.0);
  for (std::size_t t = 0; t < kProtocolTable.size(); ++t) {
    const auto& row = kProtocolTable[t];
    INFO("task " << row.id);
    CHECK(sc.tasks[t].name == std::to_string(row.id));
    CHECK(sc.tasks[t].utility == row.u);
    CHECK(sc.tasks[t].arms == row.d);
    // Arm 1 is always the best arm (PROTOCOL.md).
    CHECK(grid.best_arm(grid.state_of(sc.tasks[t])) == 0);
  }
}

TEST_CASE("any other state index decodes the same way - and includes the time dimension's wrap") {
  const Scenario sc = load_preset("paper-recommendation");
  const auto tasks = select_tasks(sc, {"1217", std::to_string(1217 + 5832 * 7)});
  CHECK(tasks[0].utility == tasks[1].utility);
  CHECK(tasks[0].arms == tasks[1].arms);
  // i = 0: u index 0 = (-2, -2, -2), d index 0 = [0, 0, 1] for every arm.
  const auto first = select_tasks(sc, {"1"});
  CHECK(first[0].utility == std::vector<double>{-2, -2, -2});
  CHECK(first[0].arms[2] == std::vector<double>{0, 0, 1});
}

TEST_CASE("covid-vaccine: the paper's costs, betas from the assumed sensitivities by Theorem 4.1, about 5x the states") {
  const Scenario sc = load_preset("covid-vaccine");
  REQUIRE(sc.num_teachers() == 3);
  CHECK(sc.teachers[0].cost == Approx(1.20 * 0.05));
  CHECK(sc.teachers[1].cost == Approx(42 * 0.05));
  CHECK(sc.teachers[2].cost == Approx(62 * 0.05));
  // sigmoid(beta (u_max - u_min)) gives back each sensitivity.
  const double sensitivity[] = {0.60, 0.80, 0.95};
  for (int m = 0; m < 3; ++m) CHECK(1.0 / (1.0 + std::exp(-sc.teachers[static_cast<std::size_t>(m)].beta * 10.0)) == Approx(sensitivity[m]));
  const HypothesisGrid grid(sc);
  CHECK(grid.joint_size() == 27000.0);
  REQUIRE(sc.tasks.size() == 1);
  const HubState truth = grid.state_of(sc.tasks[0]);
  CHECK(grid.best_arm(truth) == 0);  // Vaccine A
  CHECK(grid.arm_value(truth, 0) == Approx(25.0 / 3.0));
  CHECK(grid.arm_value(truth, 2) == Approx(5.0 / 3.0));
}

TEST_CASE("presets are listed and load and survive a JSON round trip") {
  for (const auto& p : list_presets()) {
    INFO(p.name);
    const Scenario sc = load_preset(p.name);
    CHECK(sc.name == p.name);
    const Scenario again = scenario_from_json(scenario_to_json(sc));
    CHECK(scenario_to_json(again) == scenario_to_json(sc));
  }
  CHECK_THROWS_AS(load_preset("nope"), ScenarioError);
}

TEST_CASE("select_tasks takes names and all and rejects the rest") {
  const Scenario sc = load_preset("paper-recommendation");
  CHECK(select_tasks(sc, {"all"}).size() == 20);
  CHECK_THROWS_WITH(select_tasks(sc, {"banana"}), Catch::Contains("tasks"));
  CHECK_THROWS_WITH(select_tasks(sc, {"1217", "1217"}), Catch::Contains("twice"));
  CHECK_THROWS_AS(select_tasks(sc, {"0"}), ScenarioError);
}
