// The cost model's counts (policy/step_work.h): a hand-computed example, the
// one-step lookahead's posteriors against the model's own enumeration of every
// action's outcomes (profile and chosen pairs, specific and general
// selection), and every registered policy's estimate finite, positive or
// declared beyond the model.
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "experiment/step_time.h"
#include "model/hub_model.h"
#include "policy/step_work.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

Scenario with_chosen_pairs(const Scenario& sc) {
  nlohmann::json doc = scenario_to_json(sc);
  doc["query_choice"] = "agent";
  return scenario_from_json(doc);
}

// estimate_step_times for these policy specifications.
StepTimes times_of(const Scenario& sc, std::initializer_list<const char*> specs) {
  std::vector<PolicyFactory> factories;
  for (const char* spec : specs) factories.emplace_back(parse_policy_spec(spec), sc);
  std::vector<const PolicyFactory*> policies;
  for (const auto& f : factories) policies.push_back(&f);
  return estimate_step_times(sc, policies);
}

}  // namespace

TEST_CASE("step work: a hand-computed lookahead and tree search") {
  const AnswerWork direct{108.0, 0.0};  // a posterior after an answer: 27 x (3 + 1)
  GridCounts g;
  g.utility_vectors = 27, g.distributions = 6, g.items = 3, g.arms = 2, g.teachers = 2, g.pairs = 3;
  // Belief update 27 x 4 = 108; 2 P T = 12 answers of 108 each; K N = 6 pulls of 6 x 4 + 2 x 3 = 30 each.
  const StepWork look = one_step_lookahead_work(g, direct, false);
  CHECK(look.posterior_visits == 1584.0);
  CHECK(look.posteriors == 19.0);
  CHECK(look.best_arm_calls == 0.0);
  CHECK(reference_step_seconds(look, 1e-3) == Approx(1584.0 * kSecondsPerPosteriorVisit + 19.0 * kSecondsPerPosterior));
  // ids: per outcome a belief copy (27 + 2 x 6) updated on it (27 after an answer, 6 after a pull), and 19 best-arm sweeps.
  const StepWork ids = one_step_lookahead_work(g, direct, true);
  CHECK(ids.posterior_visits == 1584.0 + 18.0 * 39.0 + 12.0 * 27.0 + 6.0 * 6.0);
  CHECK(ids.best_arm_calls == 19.0);
  // 100 simulations, expand-all (x = 100 kExpansionsPerSimulationExpandAll new action nodes), profile pairs,
  // specific: 2 query actions of 4 (share 1/2), 6 answers each; pulls 3 items. Before them the belief update and
  // the root's posterior (108 visits each, and 27 for its particles' table).
  const double x = 100.0 * kExpansionsPerSimulationExpandAll;
  const StepWork tree = tree_search_work(g, direct, 100.0, false, false, true, 1e-6, 1e9);
  CHECK(tree.posteriors == Approx(2.0 + x / 2.0 * 6.0 + x / 2.0 * 3.0));
  CHECK(tree.posterior_visits == Approx(2.0 * 108.0 + 27.0 + x / 2.0 * 6.0 * 108.0 + x / 2.0 * 3.0 * 30.0));
  CHECK(tree.summary_visits == 0.0);
  CHECK(tree.planner_seconds == Approx(1e-4));
  // General selection, chosen pairs: one query action per pair (3 of 5), both answers of each teacher (4); sampled: a node each.
  const StepWork general = tree_search_work(g, direct, 100.0, true, true, true, 0.0, 1e9);
  CHECK(general.posteriors == Approx(2.0 + x * (0.6 * 4.0 + 0.4 * 3.0)));
  const StepWork sampled = tree_search_work(g, direct, 100.0, true, true, false, 0.0, 1e9);
  CHECK(sampled.posteriors == Approx(2.0 + 100.0 * kExpansionsPerSimulationSampled));
  // A node budget of 9 stops the search after 9 of its 0.8 x 100 nodes, so after 100 x 9 / 80 simulations.
  const StepWork capped = tree_search_work(g, direct, 100.0, true, true, false, 1e-6, 9.0);
  CHECK(capped.posteriors == Approx(11.0));
  CHECK(capped.planner_seconds == Approx(1e-6 * 100.0 * 9.0 / 80.0));
  // A time budget stops a step that would take longer, and not one that would not.
  StepWork budget = tree;
  budget.budget_seconds = 0.25;
  CHECK(reference_step_seconds(budget, 1e-3) == Approx(reference_step_seconds(tree, 1e-3)));
  budget.budget_seconds = 1e-6;
  CHECK(reference_step_seconds(budget, 1e-3) == 1e-6);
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
        const double per_query_outcomes = query_action_outcomes(g, selection == Selection::General, sc.query_choice == QueryChoice::Agent);
        CHECK(per_query_outcomes == answers / (m.num_actions() - m.num_arms()));
        const AnswerWork direct = answer_work(sc, per_query_outcomes);
        REQUIRE(direct.per_action == 0.0);  // a small grid: no summaries
        CHECK(direct.per_outcome == answer_posterior_visits(g));
        const StepWork w = one_step_lookahead_work(g, direct, false);
        CHECK(w.posteriors == 1.0 + answers + pulls);
        CHECK(w.posterior_visits == answer_posterior_visits(g) * (1.0 + answers) + pull_posterior_visits(g) * pulls);
        // The tree's count of query actions: all of them when every simulation tries a query.
        const StepWork tree = tree_search_work(g, direct, 1.0, selection == Selection::General, sc.query_choice == QueryChoice::Agent, true, 0.0, 1e9);
        const double query_share = (m.num_actions() - m.num_arms()) / static_cast<double>(m.num_actions());
        const double per_query = answers / (m.num_actions() - m.num_arms());  // outcomes of one query action
        CHECK(tree.posteriors == Approx(2.0 + kExpansionsPerSimulationExpandAll * (query_share * per_query + (1.0 - query_share) * g.items)));
      }
}

TEST_CASE("step work: every registered policy is timed, in the order of the work it does, or says why not") {
  for (const Scenario& sc : {load_preset("paper-recommendation"), testing::hidden_beta_scenario()}) {
    INFO(sc.name);
    const auto seconds = [&sc](const char* spec) { return times_of(sc, {spec}).policies.front().seconds; };
    for (const auto& info : list_policies(sc)) {
      INFO(info.name);
      const PolicyFactory f(parse_policy_spec(info.name), sc);
      const StepWork w = f.step_work(sc);
      REQUIRE(w.unmodelled.empty());  // every policy at its defaults is modelled
      CHECK(std::isfinite(reference_step_seconds(w, 1e-6)));
      CHECK(reference_step_seconds(w, 1e-6) >= reference_step_seconds(belief_update_work(grid_counts(sc)), 1e-6));
    }
    // What each does beyond the belief update: one posterior per outcome; and a sweep each (ids); a search of many.
    CHECK(seconds("myopic") > 10.0 * seconds("random"));
    CHECK(seconds("kg") == seconds("myopic"));
    CHECK(seconds("ids") > seconds("myopic"));
    CHECK(seconds("ats-posterior") > 10.0 * seconds("myopic"));
    CHECK(seconds("ats-posterior:queries=1000") == Approx(2.0 * seconds("ats-posterior")).epsilon(0.01));
    // Rollouts on particles derive no posteriors: the search's own cost and the belief update only.
    CHECK(seconds("ats:rollout=random-arm") < seconds("ats"));
    // A time budget is the step's time only where it stops the search.
    const StepTimes capped = times_of(sc, {"ats:time=1e-6"});
    CHECK(capped.policies.front().budget);
    CHECK(capped.policies.front().seconds == 1e-6);
    const StepTimes loose = times_of(sc, {"ats:time=100"});
    CHECK_FALSE(loose.policies.front().budget);
    CHECK(loose.policies.front().seconds == Approx(seconds("ats")));
    // KG(*) adds every action's repeated observations: more than one-step KG, and more for more repeats.
    CHECK(seconds("kg:repeat=2") > seconds("kg"));
    CHECK(seconds("kg:repeat=8") > seconds("kg:repeat=2"));
    CHECK(seconds("kg:repeat=8,samples=128") > seconds("kg:repeat=8"));
    CHECK(PolicyFactory(parse_policy_spec("ats-posterior:repeats=4"), sc).step_work(sc).unmodelled == "repeats");
  }
  // With the betas hidden, estimate-then-plan plans over the utility vectors alone: cheaper than myopic over every beta.
  const Scenario hidden = testing::hidden_beta_scenario();
  const StepTimes both = times_of(hidden, {"estimate-then-plan", "myopic"});
  CHECK(both.policies[0].seconds < both.policies[1].seconds);
}

TEST_CASE("step work: on a large grid an answer costs its share of a summary, and summaries=off the direct pass") {
  // 5 items x 10 levels (10^5 utility vectors), 2 teachers, the uniform profile of 20 ordered pairs.
  nlohmann::json doc = {{"teachers", {{{"name", "noisy"}, {"beta", 0.5}, {"cost", 0.1}}, {{"name", "expert"}, {"beta", 5.0}, {"cost", 0.5}}}},
                        {"items", {"i0", "i1", "i2", "i3", "i4"}},
                        {"arms", {"a0", "a1"}},
                        {"grid", {{"utility_levels", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}, {"arm_resolution", 2}}}};
  const Scenario sc = scenario_from_json(doc);
  const GridCounts g = grid_counts(sc);
  const double outcomes = query_action_outcomes(g, false, false);
  REQUIRE(outcomes == 40.0);
  const AnswerWork summed = answer_work(sc, outcomes);
  // Per answer N + 1 = 6 dot products over a pair's 10 x 10 levels; the summary a few passes over 10^5.
  CHECK(summed.per_outcome == 600.0);
  CHECK(summed.per_action > 1e5);
  CHECK(summed.per_action < 6e5);
  const AnswerWork direct = answer_work(sc, outcomes, QuerySummaries::Never);
  CHECK(direct.per_outcome == answer_posterior_visits(g));
  CHECK(direct.per_action == 0.0);
  // myopic: the belief update, one summary for the root, 2 P T answers and K N pulls.
  const StepWork look = one_step_lookahead_work(g, summed, false);
  CHECK(look.posterior_visits == Approx(answer_posterior_visits(g) + 80.0 * 600.0 + 10.0 * pull_posterior_visits(g)));
  CHECK(look.summary_visits == summed.per_action);
  // The policies' estimates follow: ats-posterior's default far below its summaries=off.
  const StepTimes t = times_of(sc, {"ats-posterior", "ats-posterior:summaries=off", "myopic"});
  CHECK(t.policies[0].seconds < t.policies[1].seconds / 10.0);
}
