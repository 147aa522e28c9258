// The front ends' API: configurations checked field by field, sessions whose
// series agree with the episode they drive, and the catalog's JSON.
#include "api/episode_session.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "api/catalog.h"
#include "experiment/trace.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

std::string config_error(const std::string& text) {
  try {
    EpisodeSession session(parse_session_config(text));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("a session configuration names the field of every problem") {
  CHECK(config_error(R"({"scenario": "fruit"})") == "(accepted)");
  CHECK(config_error(R"({"scenario": "paper-recommendation", "task": 1217, "policy": "ats:queries=10", "seed": 9007199254740992, "run": 3, "steps": 5})") == "(accepted)");
  CHECK_THAT(config_error("{"), Catch::StartsWith("config: not valid JSON"));
  CHECK_THAT(config_error("[]"), Catch::StartsWith("config: must be a JSON object"));
  CHECK_THAT(config_error("{}"), Catch::StartsWith("config.scenario: missing"));
  CHECK_THAT(config_error(R"({"scenario": 3})"), Catch::StartsWith("config.scenario: must be a preset name or a scenario object"));
  CHECK_THAT(config_error(R"({"scenario": "nope"})"), Catch::StartsWith("scenario: unknown preset"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "sede": 1})"), Catch::StartsWith("config.sede: unknown key"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "seed": -1})"), Catch::StartsWith("config.seed: must lie in [0, 9007199254740992]"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "seed": 1.5})"), Catch::StartsWith("config.seed: must be an integer"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "seed": null})"), Catch::StartsWith("config.seed: must be a number, not null"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "seed": "1"})"), Catch::StartsWith("config.seed: must be a number, not string"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "steps": 0})"), Catch::StartsWith("config.steps: must lie in"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "task": "mars"})"), Catch::StartsWith("config.task:"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "policy": "naive:T=-1"})"), Catch::StartsWith("policy naive.T: must lie in"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "policy": "bogus"})"), Catch::StartsWith("policy: unknown policy"));
  CHECK_THAT(config_error(R"({"scenario": {"items": ["a"]}})"), Catch::StartsWith("arms: is required"));
  CHECK_THAT(config_error(R"({"scenario": "fruit", "memory_limit_mib": 0})"), Catch::StartsWith("config.memory_limit_mib"));
  CHECK_THAT(config_error(R"({"scenario": "paper-recommendation", "memory_limit_mib": 0.001})"), Catch::StartsWith("grid: the exact belief needs"));
}

TEST_CASE("a session keeps each teacher's posterior probability of its true beta, and says which betas are weighed") {
  nlohmann::json config = {{"policy", "random"}, {"seed", 5}, {"steps", 40}};
  config["scenario"] = scenario_to_json(testing::hidden_beta_scenario());
  EpisodeSession s(parse_session_config(config.dump()));
  REQUIRE(s.series_width("true_beta_probability") == 3);
  const auto prior = s.double_series("true_beta_probability", 0, 1);
  CHECK(prior[0] == Approx(0.5));  // 0.7 among {0, 0.7, 3} with prior weights 1 : 2 : 1
  CHECK(prior[1] == 1.0);          // a known beta
  CHECK(prior[2] == Approx(0.5));  // 0 among {0, 5}, uniform
  s.advance(40);
  const auto last = s.double_series("true_beta_probability", 40, 41);
  const ProductBelief& b = s.episode().belief();
  CHECK(last[0] == b.beta_marginal(0)[1]);
  CHECK(last[1] == 1.0);
  CHECK(last[2] == b.beta_marginal(2)[0]);
  CHECK(last[0] != prior[0]);  // 40 steps of random play, about half of them queries, moved it
  const auto info = s.info();
  CHECK(info["beta_candidates"].get<std::vector<std::vector<double>>>() == std::vector<std::vector<double>>{{0.0, 0.7, 3.0}, {}, {0.0, 5.0}});
  CHECK(info["truth"]["betas"].get<std::vector<double>>() == std::vector<double>{0.7, 2.0, 0.0});
}

TEST_CASE("a session's series hold one row per time, from the prior on, and agree with its episode") {
  EpisodeSession s(parse_session_config(R"({"scenario": "paper-recommendation", "task": "1217", "policy": "myopic", "seed": 4, "steps": 30})"));
  CHECK(s.t() == 0);
  CHECK(s.advance(10) == 10);
  CHECK(s.advance(100) == 20);
  CHECK(s.done());
  CHECK(s.advance(5) == 0);
  const auto actions = s.integer_series("action", 0, 1000);
  const auto codes = s.integer_series("code", 0, 31);
  REQUIRE(actions.size() == 31);
  CHECK(actions[0] == -1);
  const EpisodeRecord rec = s.episode().record();
  for (int t = 1; t <= 30; ++t) CHECK(codes[static_cast<std::size_t>(t)] == rec.codes[static_cast<std::size_t>(t - 1)]);
  const auto means = s.double_series("mean_utility", 0, 31);
  CHECK(means.size() == 31 * 3);
  CHECK(means[0] == Approx(3.0));  // the prior: uniform over {-2, 3, 8}
  const Eigen::VectorXd now = s.episode().belief().mean_utility();
  for (int i = 0; i < 3; ++i) CHECK(means[static_cast<std::size_t>(30 * 3 + i)] == now[i]);
  const auto marginals = s.double_series("item_marginals", 30, 31);
  CHECK(marginals.size() == 9);
  CHECK(marginals[0] + marginals[1] + marginals[2] == Approx(1.0));
  const auto best = s.double_series("arm_best_probability", 0, 31);
  CHECK(best[0] + best[1] + best[2] == Approx(1.0));
  CHECK(best[0] == Approx(1.0 / 3));  // the prior is symmetric in the arms
  const auto disc = s.double_series("discounted_return", 30, 31);
  const auto expected = s.double_series("expected_reward", 0, 31);
  double sum = 0.0, g = 1.0;
  for (int t = 1; t <= 30; ++t) sum += (g *= 0.99) * expected[static_cast<std::size_t>(t)];
  CHECK(disc[0] == Approx(sum).margin(1e-12));
  CHECK(s.insight(5)["kind"] == "lookahead");
  CHECK(s.step_json(30)["t"] == 30);
  CHECK_THROWS_AS(s.insight(31), ScenarioError);
  CHECK_THROWS_AS(s.double_series("action", 0, 1), ScenarioError);
  CHECK_THROWS_AS(s.integer_series("bogus", 0, 1), ScenarioError);
  CHECK_THROWS_AS(s.double_series("reward", 5, 2), ScenarioError);
  const std::string csv = s.trace_text("csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 31);
  CHECK(s.info()["truth"]["best_arm"] == 0);
  CHECK(s.record()["codes"].size() == 30);
}

TEST_CASE("the catalog reports presets, checks scenarios without throwing, and lists policies and suites") {
  CHECK(presets_json().size() == list_presets().size());
  const auto good = check_scenario_text(preset_json("fruit"), {});
  CHECK(good["ok"] == true);
  CHECK(good["facts"]["arms"] == 2);
  const auto bad = check_scenario_text(R"({"items": ["a", "b"], "arms": ["x"], "teachers": [{"beta": -1}], "grid": {"utility_levels": [0, 1], "arm_resolution": 1}})", {});
  CHECK(bad["ok"] == false);
  CHECK(bad["field"] == "teachers[0].beta");
  CHECK(check_scenario_text("{", {})["ok"] == false);
  const Scenario sc = load_preset("paper-recommendation");
  const auto policies = policies_json(sc);
  CHECK(policies.size() == list_policies(sc).size());
  const auto naive = std::find_if(policies.begin(), policies.end(), [](const auto& p) { return p["name"] == "naive"; });
  REQUIRE(naive != policies.end());
  CHECK((*naive)["options"][0]["key"] == "T");
  CHECK((*naive)["options"][0]["max"] == 100'000'000);
  CHECK(suites_json(sc)[0]["policies"].size() == 11);
}

TEST_CASE("a session's trace, rebuilt from its columns, equals the trace of the episode it drove") {
  const std::string config = R"({"scenario": "paper-recommendation", "task": "3191", "policy": "ats:queries=100", "seed": 2, "run": 1, "steps": 20})";
  EpisodeSession s(parse_session_config(config));
  s.advance(20);
  const OpenedEpisode opened = open_episode(parse_session_config(config));
  Episode& e = *opened.episode;
  const SeriesLayout layout(e.model());
  std::string jsonl;
  std::vector<double> row;
  while (!e.done()) {
    const StepTrace& step = e.step();  // before the belief is read: one call per statement
    layout.fill(e, &step, row);
    jsonl += trace_step_json(layout, step.t, row).dump() + "\n";
  }
  CHECK(s.trace_text("jsonl") == jsonl);
  // Step 7 alone is the trace's seventh line.
  std::size_t at = 0;
  for (int line = 1; line < 7; ++line) at = jsonl.find('\n', at) + 1;
  CHECK(s.step_json(7).dump() == jsonl.substr(at, jsonl.find('\n', at) - at));
}

TEST_CASE("a long session keeps every series but only the last insights") {
  EpisodeSession s(parse_session_config(R"({"scenario": "fruit", "policy": "random", "steps": 12000})"));
  s.advance(12000);
  CHECK(s.integer_series("action", 0, 20000).size() == 12001);
  CHECK(s.insight(12000)["kind"] == "fixed");
  CHECK(s.insight(12000 - EpisodeSession::kKeptInsights + 1)["kind"] == "fixed");
  CHECK_THROWS_WITH(s.insight(12000 - EpisodeSession::kKeptInsights), Catch::Contains("whose insight is kept"));
  CHECK(s.events(11998, 20000).size() == 3);
}

TEST_CASE("policy specifications are parsed and written by one grammar, for the front ends too") {
  const auto parsed = parse_spec_json("naive:teacher=2,T=50");
  REQUIRE(parsed["ok"] == true);
  CHECK(parsed["name"] == "naive");
  CHECK(parsed["options"] == nlohmann::ordered_json::parse(R"([{"key": "teacher", "value": "2"}, {"key": "T", "value": "50"}])"));
  CHECK(parse_spec_json("ats")["options"].empty());
  for (const char* bad : {"", ":T=1", "naive:T", "naive:T=", "naive:=3", "naive:T=1,T=2", "naive:T=1,", "naive:T=1=2", "na=ive", "a,b:T=1"}) {
    INFO(bad);
    CHECK(parse_spec_json(bad)["ok"] == false);
  }
  CHECK(parse_spec_json("naive:T=1,T=2")["message"] == "policy naive: option \"T\" given twice");
  // Written back in the order given, empty values left out; the text parses back to the same.
  const auto written = format_spec_json(R"({"name": "naive", "options": [{"key": "teacher", "value": "2"}, {"key": "eps", "value": ""}, {"key": "T", "value": "50"}]})");
  REQUIRE(written["ok"] == true);
  CHECK(written["text"] == "naive:teacher=2,T=50");
  CHECK(format_spec_json(R"({"name": "random", "options": []})")["text"] == "random");
  CHECK(format_spec_json(R"({"name": "naive", "options": [{"key": "T", "value": "1,2"}]})")["ok"] == false);
  CHECK(format_spec_json(R"({"name": "a:b"})")["ok"] == false);
  CHECK(format_spec_json(R"({"name": "naive", "options": [{"key": "T", "value": "1"}, {"key": "T", "value": "2"}]})")["ok"] == false);
  CHECK(format_spec_json("[]")["field"] == "spec");
}
