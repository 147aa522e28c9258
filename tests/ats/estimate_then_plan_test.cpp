// estimate-then-plan: the estimate of stage 2 by hand, the planner of stage 3
// on the estimated HUB, and its options.
#include "ats/estimate_then_plan.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "experiment/episode.h"
#include "registry/policy_registry.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// Two items at levels {0, 4} (prior 1:3 on y's), an arm each; teacher "a" of
// unknown beta (0 or 1), "b" known (2).
Scenario two_items() {
  return parse_scenario(R"({
    "name": "two", "items": ["x", "y"], "arms": ["p", "q"],
    "teachers": [{"name": "a", "beta": 1, "beta_candidates": [0, 1]}, {"name": "b", "beta": 2}],
    "steps": 20,
    "grid": {"utility_levels": [[0, 4], [0, 4]], "arm_resolution": 1},
    "prior": {"utility": [[1, 1], [1, 3]]},
    "truth": {"utility": [4, 0], "arms": [[1, 0], [0, 1]]}
  })");
}

}  // namespace

TEST_CASE("the prior mean gap of a pair, by hand") {
  // |x - y| is 4 unless both are equal: P(x != y) = 1/2 * 3/4 + 1/2 * 1/4 = 1/2.
  CHECK(prior_mean_gap(two_items(), 0, 1) == Approx(2.0));
  const Scenario irregular = testing::irregular_scenario();  // a: {-1, 2} prior 1:3; b: {0, 1, 4} prior 2:1:1
  const double want = 0.25 * (0.5 * 1 + 0.25 * 2 + 0.25 * 5) + 0.75 * (0.5 * 2 + 0.25 * 1 + 0.25 * 2);
  CHECK(prior_mean_gap(irregular, 0, 1) == Approx(want));
}

TEST_CASE("estimate-then-plan explores T steps, then plans with the paper's estimate over the prior mean gap") {
  const Scenario sc = two_items();
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("estimate-then-plan:T=6"), sc);
  auto policy = f.make(PolicyContext{m, 3, 0, 20, nullptr, {}});
  ProductBelief b(m);
  CHECK(policy->inspect().kind == "phase");
  // Whatever it chooses in stage 1, feed these answers: "a" says y > x once and x > y three times
  // (P = 1/4 wrong: beta-hat = ln 3), "b" says x > y twice: x is better by 5 votes to 1.
  const std::vector<std::pair<int, Observation>> steps = {
      {m.query_action(0), {-1, 1, 0, 0}}, {m.query_action(0), {-1, 0, 0, 0}}, {m.query_action(0), {-1, 0, 0, 0}},
      {m.query_action(0), {-1, 1, 1, 0}}, {m.query_action(1), {-1, 0, 0, 1}}, {m.query_action(1), {-1, 1, 1, 1}}};
  // Pair 0 is (x, y), label 1 prefers y; pair 1 is (y, x), label 1 prefers x.
  for (const auto& [action, obs] : steps) {
    const int chosen = policy->act(b);
    CHECK(chosen >= 0);
    b.update(action, obs);
    policy->observe(action, obs);
  }
  const int first_planned = policy->act(b);
  CHECK(first_planned < m.num_actions());
  // ln 3 / 2 = 0.549 for "a"; "b" keeps its known beta.
  const PolicyInsight in = policy->inspect();
  CHECK(in.kind == "lookahead");
  CHECK(in.summary.rfind("planning with myopic as if the betas were a 0.549, b 2: ", 0) == 0);
  // Its estimates are the posterior means of the estimated HUB's belief, rebuilt
  // from every observation: with "a" at exactly ln 3 / 2.
  const HubModel km(with_known_betas(sc, {std::log(3.0) / 2.0, sc.teachers[1].beta}), Selection::Specific);
  ProductBelief kb(km);
  for (const auto& [action, obs] : steps) kb.update(action, obs);
  const Estimates e = policy->estimates(b);
  for (int i = 0; i < 2; ++i) CHECK(e.utility[i] == Approx(kb.mean_utility()[i]).margin(1e-12));
}

TEST_CASE("estimate-then-plan: an undefined estimate keeps the prior mean beta; episodes reproduce; options checked") {
  const Scenario sc = two_items();
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("estimate-then-plan:T=0"), sc);
  auto policy = f.make(PolicyContext{m, 1, 0, 20, nullptr, {}});
  ProductBelief b(m);
  policy->act(b);  // no answers at all
  CHECK(policy->inspect().summary.rfind("planning with myopic as if the betas were a 0.5, b 2: ", 0) == 0);
  for (const char* spec : {"estimate-then-plan", "estimate-then-plan:T=10,plan=ats-posterior"}) {
    const Scenario hidden = testing::hidden_beta_scenario();
    const PolicyFactory pf(parse_policy_spec(spec), hidden);
    const auto model = std::make_shared<const HubModel>(hidden, Selection::Specific);
    const auto r1 = run_episode(pf, model, hidden.tasks[0], 2, 0, 30);
    CHECK(r1.codes == run_episode(pf, model, hidden.tasks[0], 2, 0, 30).codes);
  }
  CHECK_THROWS_AS(PolicyFactory(parse_policy_spec("estimate-then-plan:plan=ats"), sc), ScenarioError);
  CHECK_THROWS_AS(PolicyFactory(parse_policy_spec("estimate-then-plan:T=-1"), sc), ScenarioError);
}
