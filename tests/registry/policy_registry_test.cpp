#include "registry/policy_registry.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "policy/baselines.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"

using namespace hublab;

namespace {
std::string error_of(const std::string& spec) {
  const Scenario sc = load_preset("paper-recommendation");
  try {
    PolicyFactory f(parse_policy_spec(spec), sc);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST_CASE("policy specifications parse into a name and options") {
  const PolicySpec s = parse_policy_spec("naive:T=50,teacher=2");
  CHECK(s.name == "naive");
  CHECK(s.options.at("T") == "50");
  CHECK(s.options.at("teacher") == "2");
  CHECK(s.text == "naive:T=50,teacher=2");
  CHECK(parse_policy_spec("random").options.empty());
  CHECK_THROWS_AS(parse_policy_spec(":T=1"), ScenarioError);
  CHECK_THROWS_AS(parse_policy_spec("naive:T"), ScenarioError);
  CHECK_THROWS_AS(parse_policy_spec("naive:T=1,T=2"), ScenarioError);
  CHECK_THROWS_AS(parse_policy_spec("naive:T=1,"), ScenarioError);
}

TEST_CASE("bad policy options are named in the error") {
  CHECK(error_of("random") == "(accepted)");
  CHECK(error_of("naive:T=50,teacher=Professor 2,estimator=original,pool=1,eps=0.001") == "(accepted)");
  CHECK_THAT(error_of("ats-banana"), Catch::Contains("unknown policy \"ats-banana\""));
  CHECK_THAT(error_of("naive:T=-1"), Catch::Contains("policy naive.T"));
  CHECK_THAT(error_of("naive:T=ten"), Catch::Contains("policy naive.T"));
  CHECK_THAT(error_of("naive:teacher=4"), Catch::Contains("policy naive.teacher"));
  CHECK_THAT(error_of("naive:teacher=1"), Catch::Contains("beta 0"));
  CHECK_THAT(error_of("naive:estimator=best"), Catch::Contains("policy naive.estimator"));
  CHECK_THAT(error_of("naive:horizon=5"), Catch::Contains("policy naive.horizon: unknown option"));
  CHECK_THAT(error_of("random:x=1"), Catch::Contains("takes none"));
}

TEST_CASE("naive's default teacher is the one of median beta") {
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("naive:T=10"), sc);
  auto p = f.make(PolicyContext{m, 1, 0, 0, nullptr, {}});
  ProductBelief b(m);
  bool asked = false;
  for (int t = 0; t < 10; ++t) {
    const int a = p->act(b);
    if (!m.is_arm(a)) {
      CHECK(m.teacher_of(a) == 1);
      asked = true;
    }
    p->observe(a, Observation{m.is_arm(a) ? 0 : -1, m.is_arm(a) ? -1 : 0, m.is_arm(a) ? -1 : 1, m.is_arm(a) ? -1 : 1});
  }
  CHECK(asked);
}

TEST_CASE("random draws only its own actions and the oracle pulls the true best arm") {
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  ProductBelief b(m);
  RandomPolicy arms(PolicyContext{m, 5, 0, 0, nullptr, {}}, true), all(PolicyContext{m, 5, 0, 0, nullptr, {}}, false);
  std::vector<int> seen(6, 0);
  for (int t = 0; t < 600; ++t) {
    CHECK(m.is_arm(arms.act(b)));
    ++seen[static_cast<std::size_t>(all.act(b))];
  }
  for (int c : seen) CHECK(c > 50);
  const HubState truth = m.grid().state_of(sc.tasks[3]);
  OraclePolicy oracle(PolicyContext{m, 1, 0, 0, &truth, {}});
  CHECK(oracle.act(b) == m.grid().best_arm(truth));
  CHECK(oracle.estimates(b).arm_values[0] == Approx(3.0));
  CHECK_THROWS(OraclePolicy(PolicyContext{m, 1, 0, 0, nullptr, {}}));
}

TEST_CASE("every policy lists its options from the getters that parse them") {
  const Scenario sc = load_preset("paper-recommendation");
  const auto all = list_policies(sc);
  // Every registered policy (registry/policy_list.inc), each name once; the checks below hold for each.
  std::set<std::string> names;
  for (const auto& p : all) CHECK(names.insert(p.name).second);
  CHECK_FALSE(names.empty());
  const auto policy = [&](const std::string& name) {
    for (const auto& p : all)
      if (p.name == name) return p;
    FAIL("no policy " << name);
    return PolicyInfo{};
  };
  for (const auto& p : all) {
    INFO(p.name);
    CHECK(!p.summary.empty());
    CHECK(p.reads_truth == (p.name == "oracle"));
    // Every listed option is accepted at its default, and rejected out of range.
    for (const auto& o : p.options) {
      INFO(o.key);
      CHECK(!o.help.empty());
      if (!o.default_text.empty()) CHECK(error_of(p.name + ":" + o.key + "=" + o.default_text) == "(accepted)");
      if (o.type == OptionType::Int || o.type == OptionType::Double) {
        if (std::isfinite(o.max)) CHECK_THAT(error_of(p.name + ":" + o.key + "=" + format_number(o.max * 2 + 1)), Catch::Contains("policy " + p.name + "." + o.key + ": must lie in"));
        CHECK_THAT(error_of(p.name + ":" + o.key + "=" + format_number(o.min - 1)), Catch::Contains("must lie in"));
      }
      if (o.type == OptionType::Choice)
        for (const auto& c : o.choices)
          if (error_of(p.name + ":" + o.key + "=" + c) != "(accepted)") CHECK_THAT(error_of(p.name + ":" + o.key + "=" + c), !Catch::Contains(o.key + ": \""));
    }
  }
  const auto naive = policy("naive");
  REQUIRE(naive.options.size() == 5);
  CHECK(naive.options[0].key == "T");
  CHECK(naive.options[0].default_text == "50");
  CHECK(naive.options[0].min == 0);
  CHECK(naive.options[1].type == OptionType::Teacher);
  CHECK(naive.options[1].choices == std::vector<std::string>{"Professor 1", "Professor 2", "Professor 3"});
  const auto posterior = policy("ats-posterior");
  auto option = [&](const std::string& key) {
    for (const auto& o : posterior.options)
      if (o.key == key) return o;
    FAIL("no option " << key);
    return OptionSchema{};
  };
  // Defaults differ per family member, and the schema says so.
  CHECK(option("queries").default_text == "500");
  CHECK(option("c").default_text == "5");
  CHECK(option("rollout").default_text == "posterior");
  CHECK(option("time").default_text.empty());
  CHECK(policy("ats").options[0].default_text == "1000");
  CHECK_THAT(options_help(naive), Catch::Contains("T=50 (int in [0, 100000000]): exploration steps"));
}

TEST_CASE("every policy shows what it thinks through inspect()") {
  const Scenario sc = load_preset("paper-recommendation");
  for (const auto& info : list_policies(sc)) {
    const std::string spec = info.name.rfind("ats", 0) == 0 ? info.name + ":queries=200"
                             : info.name == "naive" || info.name == "estimate-then-plan" ? info.name + ":T=3"
                                                                                         : info.name;
    INFO(spec);
    const PolicyFactory f(parse_policy_spec(spec), sc);
    const HubModel m(sc, f.selection());
    const HubState truth = m.grid().state_of(sc.tasks[0]);
    auto p = f.make(PolicyContext{m, 3, 0, 100, &truth, {}});
    CHECK(!p->inspect().summary.empty());
    ProductBelief b(m);
    Rng world(4);
    for (int t = 0; t < 5; ++t) {
      const int a = p->act(b);
      const PolicyInsight in = p->inspect();
      CHECK(!in.summary.empty());
      if (in.kind == "planner") {
        CHECK(in.tree_queries == 200);
        int visits = 0;
        for (const auto& r : in.actions) visits += r.visits;
        // With tree reuse (ats-posterior) the root keeps the visits of earlier searches.
        if (t == 0 || info.name != "ats-posterior") CHECK(visits == 200);
        else CHECK(visits > 200);
        CHECK(in.observation_nodes > 0);
        CHECK(in.best_path.size() >= 1);
      } else if (in.kind == "lookahead") {
        CHECK(in.actions.size() == static_cast<std::size_t>(m.num_actions()));
        double best = -1e300;
        for (const auto& r : in.actions) best = std::max(best, r.value);
        CHECK(in.actions[static_cast<std::size_t>(a)].value >= best - 1e-9);
      } else if (in.kind == "sampling") {
        CHECK(in.actions.size() == static_cast<std::size_t>(m.num_actions()));
        double total = 0.0;
        for (const auto& r : in.actions) total += r.value;
        CHECK(total == Approx(1.0));
        CHECK(in.actions[static_cast<std::size_t>(a)].value > 0.0);  // drawn from it
      } else if (in.kind == "phase") {
        CHECK_THAT(in.summary, Catch::Contains(t < 3 ? "exploring" : "exploiting"));
      } else {
        CHECK(in.kind == "fixed");
        CHECK(in.actions.empty());
      }
      const Observation o = m.sample_observation(truth, a, world);
      b.update(a, o);
      p->observe(a, o);
    }
  }
}
