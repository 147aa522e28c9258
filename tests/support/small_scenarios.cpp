#include "support/small_scenarios.h"

#include "scenario/scenario_json.h"

namespace hublab::testing {

Scenario irregular_scenario() {
  return parse_scenario(R"({
    "name": "irregular",
    "items": ["a", "b", "c"],
    "arms": ["left", "right"],
    "teachers": [{"name": "t1", "beta": 0.7, "cost": 0.1}, {"name": "t2", "beta": 2.0, "cost": 0.5},
                 {"name": "t0", "beta": 0.0, "cost": 0.0}],
    "discount": 0.9,
    "steps": 30,
    "query_profile": [{"pair": ["a", "b"], "weight": 3}, {"pair": ["c", "a"], "weight": 1},
                      {"pair": ["b", "c"], "weight": 2}, {"pair": [2, 1], "weight": 0.5}],
    "grid": {"utility_levels": [[-1, 2], [0, 1, 4], [0.5, 3]], "arm_resolution": 2},
    "prior": {"utility": [[1, 3], [2, 1, 1], [1, 1]], "arms": [[1, 2, 3, 4, 5, 6], [6, 1, 1, 1, 1, 2]]},
    "tasks": [{"name": "t", "utility": [2, 1, 0.5], "arms": [[0.5, 0, 0.5], [0, 1, 0]]}]
  })");
}

Scenario hidden_beta_scenario() {
  Scenario sc = irregular_scenario();
  sc.name = "hidden-beta";
  sc.teachers[0].beta_candidates = {0.0, 0.7, 3.0};
  sc.teachers[0].beta_prior = {1.0, 2.0, 1.0};
  sc.teachers[2].beta_candidates = {0.0, 5.0};
  return parse_scenario(scenario_to_json(sc).dump());  // through the file format, validated
}

Scenario distinct_beta_scenario() {
  Scenario sc = hidden_beta_scenario();
  sc.name = "distinct-betas";
  sc.teachers[2].beta_candidates = {0.0, 2.0, 5.0};
  sc.prior.betas = BetaProfiles::Distinct;
  return parse_scenario(scenario_to_json(sc).dump());  // through the file format, validated
}

Scenario uniform_scenario() {
  return parse_scenario(R"({
    "name": "uniform",
    "items": ["a", "b", "c"],
    "arms": ["left", "right"],
    "teachers": [{"name": "t1", "beta": 0.7}, {"name": "t2", "beta": 2.0}],
    "grid": {"utility_levels": [[-1, 2], [0, 1, 4], [0.5, 3]], "arm_resolution": 2},
    "truth": {"utility": [-1, 4, 3], "arms": [[0, 0.5, 0.5], [1, 0, 0]]}
  })");
}

Scenario with_agent_choice(Scenario sc) {
  sc.name += "-chosen-pairs";
  sc.query_choice = QueryChoice::Agent;
  return parse_scenario(scenario_to_json(sc).dump());  // through the file format, validated
}

}  // namespace hublab::testing
