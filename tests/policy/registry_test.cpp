#include "policy/registry.h"

#include <catch2/catch.hpp>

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
