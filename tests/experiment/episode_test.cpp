#include "experiment/episode.h"

#include <catch2/catch.hpp>

#include "experiment/plan.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "support/small_scenarios.h"

using namespace hublab;

TEST_CASE("seed and task and run fixes an episode and anything else changes it") {
  const Scenario sc = load_preset("paper-recommendation");
  const auto m = std::make_shared<const HubModel>(sc, Selection::Specific);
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

TEST_CASE("an episode steps one at a time, with the belief updated and the record kept") {
  const Scenario sc = load_preset("fruit");
  const auto m = std::make_shared<const HubModel>(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("random"), sc);
  Episode episode(m, f, sc.tasks[0], 3, 0, 50);
  ProductBelief mirror(*m);  // the same updates, made here
  double discounted = 0.0, gamma_t = 1.0;
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    CHECK(s.t == episode.t());
    mirror.update(s.action, s.observation);
    CHECK(episode.belief().utility_weights() == mirror.utility_weights());
    CHECK(step_code(*m, s.action, s.observation) == (m->is_arm(s.action) ? s.action : 2 + s.observation.teacher));
    gamma_t *= m->discount();
    discounted += gamma_t * s.reward;
  }
  CHECK(episode.t() == 50);
  CHECK_THROWS_AS(episode.step(), std::logic_error);
  const EpisodeRecord rec = episode.record();
  CHECK(rec.codes.size() == 50);
  CHECK(rec.sampled_discounted == Approx(discounted).margin(1e-12));
  CHECK(rec.utility_estimate.size() == 2);
  CHECK(rec.utility_estimate[0] == Approx(episode.belief().mean_utility()[0]).margin(1e-15));
}

TEST_CASE("stepping an episode and running it whole give the same record, for every policy") {
  const Scenario sc = load_preset("paper-recommendation");
  for (const auto& info : list_policies(sc)) {
    const std::string spec = info.name.rfind("ats", 0) == 0 ? info.name + ":queries=100" : info.name;
    INFO(spec);
    const PolicyFactory f(parse_policy_spec(spec), sc);
    const auto m = std::make_shared<const HubModel>(sc, f.selection());
    Episode e(m, f, sc.tasks[2], 7, 1, 40);
    std::vector<int> codes;
    while (!e.done()) codes.push_back(step_code(*m, e.step().action, e.last().observation));
    const EpisodeRecord whole = run_episode(f, m, sc.tasks[2], 7, 1, 40);
    CHECK(whole.codes == codes);
    CHECK(record_to_json(whole) == record_to_json(e.record()));
  }
}

TEST_CASE("an episode owns what it needs: the scenario and factory may go away") {
  std::unique_ptr<Episode> e;
  {
    const Scenario sc = load_preset("fruit");
    const PolicyFactory f(parse_policy_spec("ats-posterior:queries=50"), sc);
    e = std::make_unique<Episode>(std::make_shared<const HubModel>(sc, f.selection()), f, sc.tasks[0], 1, 0, 5);
  }
  while (!e->done()) e->step();
  CHECK(e->inspect().kind == "planner");
  CHECK(e->inspect().tree_queries == 50);
  CHECK(e->model().scenario().name == "fruit");
}

TEST_CASE("a model of the wrong selection mode is refused") {
  const Scenario sc = load_preset("fruit");
  const auto general = std::make_shared<const HubModel>(sc, Selection::General);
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
  const auto m = std::make_shared<const HubModel>(c.scenario, Selection::Specific);
  const EpisodeRecord r = run_episode(f, m, c.tasks[0], 1, 2, 10);
  const EpisodeRecord r2 = record_from_json(nlohmann::json::parse(record_to_json(r).dump()));
  CHECK(r2.codes == r.codes);
  // The results file's line, written without the JSON document, is the same bytes.
  CHECK(record_to_line(r) == record_to_json(r).dump());
  EpisodeRecord odd = r;
  odd.policy = "naive:T=5,\"quoted\" \u00e9";
  odd.codes.clear();
  odd.sampled_discounted = -1e-300;
  CHECK(record_to_line(odd) == record_to_json(odd).dump());
  CHECK(r2.sampled_discounted == r.sampled_discounted);
  CHECK(r2.utility_estimate == r.utility_estimate);
  // The record carries its run's master seed (1 here), and a seed above 2^63 survives the trip.
  REQUIRE(r.seed.has_value());
  CHECK(*r.seed == 1);
  CHECK(r2.seed == r.seed);
  odd.seed = 18446744073709551615ull;
  CHECK(record_to_line(odd) == record_to_json(odd).dump());
  CHECK(record_from_json(record_to_json(odd)).seed == odd.seed);
}

TEST_CASE("a results record read back is checked, not converted (found by fuzz_results_file)") {
  const EpisodeRecord good{"random", "figure-1", 0, {0, 1, 2}, 1.5, 2.0, {5.0, 5.0}, {5.0, 5.0}, {}, std::nullopt};
  nlohmann::json j = record_to_json(good);
  CHECK(record_to_json(record_from_json(j)) == j);
  j["run"] = 2.2e45;  // a JSON float read as an int was undefined behaviour
  CHECK_THROWS_WITH(record_from_json(j), "record.run: must be an integer");
  j = record_to_json(good);
  j["codes"][1] = -4;
  CHECK_THROWS_WITH(record_from_json(j), "record.codes[1]: out of range [0, 1000000]");
  j = record_to_json(good);
  j.erase("task");
  CHECK_THROWS_WITH(record_from_json(j), "record.task: is required");

  ExperimentConfig cfg;
  cfg.scenario = load_preset("fruit");
  cfg.tasks = cfg.scenario.tasks;
  cfg.policies = {"random"};
  cfg.runs = 1;
  cfg.steps = 3;
  CHECK_NOTHROW(check_record(cfg, good));  // no seed: a record written before records carried it
  cfg.seed = 7;
  EpisodeRecord seeded = good;
  seeded.seed = 7;
  CHECK_NOTHROW(check_record(cfg, seeded));
  seeded.seed = 8;  // another seed's record of the same key
  CHECK_THROWS_WITH(check_record(cfg, seeded), Catch::Contains("was made by a run of seed 8, and this experiment's seed is 7"));
  j = record_to_json(good);
  j["seed"] = -1;
  CHECK_THROWS_WITH(record_from_json(j), Catch::Contains("record.seed: must be an integer >= 0"));
  EpisodeRecord bad = good;
  bad.codes[2] = 4;  // fruit has 2 arms and 2 teachers: codes 0..3
  CHECK_THROWS_WITH(check_record(cfg, bad), "record of policy random, task figure-1, run 0: step code 4 is not an action of the scenario");
  bad = good;
  bad.run = 1;
  CHECK_THROWS_WITH(check_record(cfg, bad), "record of policy random, task figure-1, run 1: the run index is beyond the experiment's runs");
}

TEST_CASE("a results header does not carry the scenario's description") {
  ExperimentConfig c;
  c.scenario = load_preset("fruit");
  c.scenario.description = std::string(1 << 20, 'x');  // a megabyte of prose
  c.tasks = c.scenario.tasks;
  c.policies = {"random"};
  c.runs = 1;
  c.steps = 5;
  const std::string header = config_to_json(c).dump();
  CHECK(header.size() < 10000);
  CHECK(config_from_json(nlohmann::json::parse(header)).scenario.items == c.scenario.items);
}

TEST_CASE("with hidden betas a record keeps, per teacher and step, the belief's probability of its true beta") {
  const Scenario sc = testing::hidden_beta_scenario();
  const auto m = std::make_shared<const HubModel>(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("random"), sc);
  Episode episode(m, f, sc.tasks[0], 5, 0, 40);
  ProductBelief mirror(*m);
  std::vector<std::vector<double>> want(3);
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    mirror.update(s.action, s.observation);
    want[0].push_back(mirror.beta_marginal(0)[1]);  // t1 is truly 0.7, its second candidate
    want[2].push_back(mirror.beta_marginal(2)[0]);  // t0 truly 0, its first
  }
  const EpisodeRecord r = episode.record();
  REQUIRE(r.true_beta_probability.size() == 3);
  CHECK(r.true_beta_probability[0] == want[0]);
  CHECK(r.true_beta_probability[1].empty());  // t2's beta is known
  CHECK(r.true_beta_probability[2] == want[2]);
  CHECK(record_to_line(r) == record_to_json(r).dump());
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(record_to_line(r)));
  CHECK(back.true_beta_probability == r.true_beta_probability);
  // A results file's record must carry them exactly so.
  ExperimentConfig c;
  c.scenario = sc;
  c.tasks = sc.tasks;
  c.policies = {"random"};
  c.runs = 1;
  c.steps = 40;
  c.seed = 5;  // the episode's above
  CHECK_NOTHROW(check_record(c, back));
  EpisodeRecord bad = back;
  bad.true_beta_probability[1].push_back(0.5);
  CHECK_THROWS_WITH(check_record(c, bad), Catch::Contains("t2's true beta"));
  bad = back;
  bad.true_beta_probability.pop_back();
  CHECK_THROWS_AS(check_record(c, bad), ScenarioError);
  bad = back;
  bad.true_beta_probability.clear();
  CHECK_THROWS_AS(check_record(c, bad), ScenarioError);
}
