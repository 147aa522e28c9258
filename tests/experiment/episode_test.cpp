#include "experiment/episode.h"

#include <catch2/catch.hpp>

#include "experiment/plan.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"

using namespace hublab;

TEST_CASE("seed and task and run fixes an episode and anything else changes it") {
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("random"), sc);
  const auto a = run_episode(f, m, sc.tasks[0], 1, 0, 200);
  const auto b = run_episode(f, m, sc.tasks[0], 1, 0, 200);
  CHECK(a.codes == b.codes);
  CHECK(a.sampled_discounted == b.sampled_discounted);
  CHECK(run_episode(f, m, sc.tasks[0], 1, 1, 200).codes != a.codes);
  CHECK(run_episode(f, m, sc.tasks[0], 2, 0, 200).codes != a.codes);
  CHECK(run_episode(f, m, sc.tasks[1], 1, 0, 200).codes != a.codes);
  CHECK(a.codes.size() == 200);
}

TEST_CASE("an episode's trace callback sees every step with the updated belief") {
  const Scenario sc = load_preset("fruit");
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("random"), sc);
  int steps = 0;
  double expected_sum = 0.0;
  const auto rec = run_episode(f, m, sc.tasks[0], 3, 0, 50, [&](const StepTrace& s) {
    ++steps;
    CHECK(s.t == steps);
    CHECK(s.belief != nullptr);
    expected_sum += s.expected_reward;
    CHECK(step_code(m, s.action, s.observation) == (m.is_arm(s.action) ? s.action : 2 + s.observation.teacher));
  });
  CHECK(steps == 50);
  CHECK(rec.utility_estimate.size() == 2);
}

TEST_CASE("a model of the wrong selection mode is refused") {
  const Scenario sc = load_preset("fruit");
  const HubModel general(sc, Selection::General);
  const PolicyFactory f(parse_policy_spec("random"), sc);
  CHECK_THROWS(run_episode(f, general, sc.tasks[0], 1, 0, 5));
}

TEST_CASE("shards partition the plan and configs and records round-trip through JSON") {
  ExperimentConfig c;
  c.scenario = load_preset("fruit");
  c.tasks = c.scenario.tasks;
  c.policies = {"random", "oracle", "naive:T=5"};
  c.runs = 7;
  c.steps = 10;
  const auto plan = plan_episodes(c);
  CHECK(plan.size() == 21);
  for (int n : {1, 2, 5}) {
    std::vector<int> owners(plan.size(), 0);
    for (int i = 1; i <= n; ++i)
      for (std::size_t p = 0; p < plan.size(); ++p) owners[p] += Shard{i, n}.contains(p);
    for (int o : owners) CHECK(o == 1);
  }
  CHECK(parse_shard("2/3").index == 2);
  CHECK_THROWS_AS(parse_shard("0/3"), ScenarioError);
  CHECK_THROWS_AS(parse_shard("4/3"), ScenarioError);
  CHECK_THROWS_AS(parse_shard("2-3"), ScenarioError);
  CHECK_THROWS_AS(parse_shard("2/3x"), ScenarioError);
  const auto back = config_from_json(nlohmann::json::parse(config_to_json(c).dump()));
  CHECK(config_to_json(back) == config_to_json(c));
  const PolicyFactory f(parse_policy_spec("naive:T=5"), c.scenario);
  const HubModel m(c.scenario, Selection::Specific);
  const EpisodeRecord r = run_episode(f, m, c.tasks[0], 1, 2, 10);
  const EpisodeRecord r2 = record_from_json(nlohmann::json::parse(record_to_json(r).dump()));
  CHECK(r2.codes == r.codes);
  CHECK(r2.sampled_discounted == r.sampled_discounted);
  CHECK(r2.utility_estimate == r.utility_estimate);
}
