// The cost model's counts (policy/step_work.h): a hand-computed example, the
// one-step lookahead's posteriors against the model's own enumeration of every
// action's outcomes (profile and chosen pairs, specific and general
// selection), and every registered policy's estimate finite, positive or
// declared beyond the model.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "model/hub_model.h"
#include "policy/step_work.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"

using namespace hublab;

namespace {

Scenario with_chosen_pairs(const Scenario& sc) {
  nlohmann::json doc = scenario_to_json(sc);
  doc["query_choice"] = "agent";
  return scenario_from_json(doc);
}

}  // namespace

TEST_CASE("step work: a hand-computed lookahead and tree search") {
  GridCounts g;
  g.utility_vectors = 27, g.distributions = 6, g.items = 3, g.arms = 2, g.teachers = 2, g.pairs = 3;
  // Belief update 27 x 4 = 108; 2 P T = 12 answers of 108 each; K N = 6 pulls of 6 x 4 + 2 x 3 = 30 each.
  const StepWork look = one_step_lookahead_work(g, true);
  CHECK(look.posterior_visits == 108.0 + 12.0 * 108.0 + 6.0 * 30.0);
  CHECK(look.posteriors == 19.0);
  CHECK(look.best_arm_calls == 19.0);
  CHECK(reference_step_seconds(look, 1e-3) == Approx(1584.0 * kSecondsPerPosteriorVisit + 19.0 * kSecondsPerPosterior + 19.0 * 1e-3));
  // 100 simulations, expand-all (x = 100 kExpansionsPerSimulationExpandAll new action nodes), profile pairs,
  // specific: 2 query actions of 4 (share 1/2), 6 answers each; pulls 3 items.
  const double x = 100.0 * kExpansionsPerSimulationExpandAll;
  const StepWork tree = tree_search_work(g, 100.0, false, false, true, 1e-6);
  CHECK(tree.posteriors == Approx(1.0 + x / 2.0 * 6.0 + x / 2.0 * 3.0));
  CHECK(tree.posterior_visits == Approx(108.0 + x / 2.0 * 6.0 * 108.0 + x / 2.0 * 3.0 * 30.0));
  CHECK(tree.planner_seconds == Approx(1e-4));
  // General selection, chosen pairs: one query action per pair (3 of 5), both answers of each teacher (4); sampled: a node each.
  const StepWork general = tree_search_work(g, 100.0, true, true, true, 0.0);
  CHECK(general.posteriors == Approx(1.0 + x * (0.6 * 4.0 + 0.4 * 3.0)));
  const StepWork sampled = tree_search_work(g, 100.0, true, true, false, 0.0);
  CHECK(sampled.posteriors == Approx(1.0 + 100.0 * kExpansionsPerSimulationSampled));
  StepWork budget = tree;
  budget.budget_seconds = 0.25;
  CHECK(reference_step_seconds(budget, 1e-3) == 0.25);
}

TEST_CASE("step work: the lookahead counts every outcome of every action of the model") {
  for (const Scenario& base : {load_preset("paper-recommendation"), load_preset("fruit")})
    for (const Scenario& sc : {base, with_chosen_pairs(base)})
      for (const Selection selection : {Selection::Specific, Selection::General}) {
        INFO(sc.name << (sc.query_choice == QueryChoice::Agent ? " chosen pairs" : " profile")
                     << (selection == Selection::General ? " general" : " specific"));
        const HubModel m(sc, selection);
        double answers = 0.0, pulls = 0.0;
        std::vector<Observation> outcomes;
        for (int a = 0; a < m.num_actions(); ++a) {
          outcomes.clear();
          m.observations(a, outcomes);
          (m.is_arm(a) ? pulls : answers) += static_cast<double>(outcomes.size());
        }
        const GridCounts g = grid_counts(sc);
        const StepWork w = one_step_lookahead_work(g, false);
        CHECK(w.posteriors == 1.0 + answers + pulls);
        CHECK(w.posterior_visits == answer_posterior_visits(g) * (1.0 + answers) + pull_posterior_visits(g) * pulls);
        // The tree's count of query actions: all of them when every simulation tries a query.
        const StepWork tree = tree_search_work(g, 1.0, selection == Selection::General, sc.query_choice == QueryChoice::Agent, true, 0.0);
        const double query_share = (m.num_actions() - m.num_arms()) / static_cast<double>(m.num_actions());
        const double per_query = answers / (m.num_actions() - m.num_arms());  // outcomes of one query action
        CHECK(tree.posteriors == Approx(1.0 + kExpansionsPerSimulationExpandAll * (query_share * per_query + (1.0 - query_share) * g.items)));
      }
}

TEST_CASE("step work: every registered policy is timed or says why not") {
  const Scenario sc = load_preset("paper-recommendation");
  for (const auto& info : list_policies(sc)) {
    INFO(info.name);
    const PolicyFactory f(parse_policy_spec(info.name), sc);
    const StepWork w = f.step_work(sc);
    REQUIRE(w.unmodelled.empty());  // every policy at its defaults is modelled
    const double seconds = reference_step_seconds(w, 1e-6);
    CHECK(std::isfinite(seconds));
    CHECK(seconds > 0.0);
  }
  CHECK(PolicyFactory(parse_policy_spec("kg:repeat=8"), sc).step_work(sc).unmodelled == "repeat");
  CHECK(PolicyFactory(parse_policy_spec("ats-posterior:repeats=4"), sc).step_work(sc).unmodelled == "repeats");
  CHECK(PolicyFactory(parse_policy_spec("ats:time=0.5"), sc).step_work(sc).budget_seconds == 0.5);
}
