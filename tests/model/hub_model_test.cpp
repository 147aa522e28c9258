#include "model/hub_model.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "model/environment.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// Every observation an action can produce.
std::vector<Observation> all_observations(const HubModel& m, int action) {
  std::vector<Observation> out;
  if (m.is_arm(action)) {
    for (int i = 0; i < m.grid().num_items(); ++i) out.push_back({i, -1, -1, -1});
    return out;
  }
  for (int t = 0; t < m.num_teachers(); ++t)
    for (int q = 0; q < static_cast<int>(m.scenario().query_profile.size()); ++q)
      for (int l = 0; l < 2; ++l) out.push_back({-1, q, l, t});
  return out;
}

}  // namespace

TEST_CASE("the Boltzmann preference matches equation 1 of the paper") {
  // P(i > j) = exp(b u_i) / (exp(b u_i) + exp(b u_j)); label 1 means the second item wins.
  const double b = 0.7, ui = 2.0, uj = -1.0;
  CHECK(preference_likelihood(b, uj, ui) == Approx(std::exp(b * uj) / (std::exp(b * ui) + std::exp(b * uj))));
  CHECK(preference_likelihood(0.0, -5.0, 5.0) == 0.5);
  // Extreme gaps stay finite and exact.
  CHECK(preference_likelihood(50.0, -2.0, 8.0) > 0.0);
  CHECK(preference_likelihood(50.0, 8.0, -2.0) == 1.0);
}

TEST_CASE("a teacher of unknown rationality answers with the state's beta: the truth's in the world") {
  const Scenario sc = testing::hidden_beta_scenario();
  const HubModel m(sc, Selection::Specific);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  const auto& q = sc.query_profile[0];
  const double gap = sc.tasks[0].utility[static_cast<std::size_t>(q.second)] - sc.tasks[0].utility[static_cast<std::size_t>(q.first)];
  // t1 is truly 0.7, t0 truly 0 (a coin flip), whatever their candidates.
  CHECK(m.observation_probability(truth, m.query_action(0), {-1, 0, 1, 0}) == Approx(m.query_pair_probability(0) / (1.0 + std::exp(-0.7 * gap))));
  CHECK(m.observation_probability(truth, m.query_action(2), {-1, 0, 1, 2}) == Approx(m.query_pair_probability(0) * 0.5));
  // The same utilities with t1's candidate 3 instead.
  HubState other = truth;
  other.utility += 12;  // t1's candidate index 1 -> 2
  CHECK(m.observation_probability(other, m.query_action(0), {-1, 0, 1, 0}) == Approx(m.query_pair_probability(0) / (1.0 + std::exp(-3.0 * gap))));
}

TEST_CASE("observation probabilities sum to one for every state and action - both selection modes, either query choice") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::with_agent_choice(testing::irregular_scenario())})
  for (Selection sel : {Selection::Specific, Selection::General}) {
    INFO(sc.name);
    const HubModel m(sc, sel);
    const int pairs = sc.query_choice == QueryChoice::Agent ? static_cast<int>(sc.query_profile.size()) : 1;
    CHECK(m.num_actions() == 2 + (sel == Selection::Specific ? 3 : 1) * pairs);
    for (std::uint32_t u = 0; u < m.grid().num_utility_vectors(); ++u)
      for (std::uint32_t d = 0; d < m.grid().num_distributions(); ++d) {
        const HubState s{u, {d, 5 - d}};
        for (int a = 0; a < m.num_actions(); ++a) {
          double total = 0.0;
          for (const auto& o : all_observations(m, a)) total += m.observation_probability(s, a, o);
          CHECK(total == Approx(1.0).margin(1e-12));
        }
      }
  }
}

TEST_CASE("sampled observations follow observation_probability (5 standard errors)") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::with_agent_choice(testing::irregular_scenario())})
  for (Selection sel : {Selection::Specific, Selection::General}) {
    INFO(sc.name);
    const HubModel m(sc, sel);
    const HubState s = m.grid().state_of(sc.tasks[0]);
    Rng rng(99);
    for (int a = 0; a < m.num_actions(); ++a) {
      const int n = 60000;
      std::map<std::tuple<int, int, int, int>, int> counts;
      for (int k = 0; k < n; ++k) {
        const Observation o = m.sample_observation(s, a, rng);
        ++counts[{o.item, o.pair, o.label, o.teacher}];
      }
      for (const auto& o : all_observations(m, a)) {
        const double p = m.observation_probability(s, a, o);
        const int c = counts[{o.item, o.pair, o.label, o.teacher}];
        CHECK(std::abs(c - n * p) <= 5 * std::sqrt(n * p * (1 - p)) + 1e-9);
      }
    }
  }
}

TEST_CASE("rewards: expected arm utility - minus the answering teacher's cost") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel spec(sc, Selection::Specific);
  const HubModel gen(sc, Selection::General);
  const HubState s = spec.grid().state_of(sc.tasks[0]);
  CHECK(spec.expected_reward(s, 0) == Approx(1.25));
  CHECK(spec.expected_reward(s, 3) == -0.5);
  CHECK(spec.action_name(3) == "ask t2");
  CHECK(gen.action_name(2) == "query");
  CHECK(gen.expected_reward(s, 2) == Approx(-0.2));
  CHECK(gen.step_reward(s, 2, Observation{-1, 0, 1, 1}) == -0.5);
  CHECK(spec.query_action(2) == 4);
  CHECK(gen.query_action(2) == 2);
}

TEST_CASE("when the agent chooses the pair, a query action names the teacher and the pair") {
  const Scenario sc = testing::with_agent_choice(testing::irregular_scenario());
  const HubModel spec(sc, Selection::Specific);
  const HubModel gen(sc, Selection::General);
  const int pairs = static_cast<int>(sc.query_profile.size());
  // Action K + m |Q| + q asks teacher m about pair q; under general selection K + q.
  for (int m = 0; m < 3; ++m)
    for (int q = 0; q < pairs; ++q) {
      const int a = spec.query_action(m, q);
      CHECK(a == 2 + m * pairs + q);
      CHECK(spec.teacher_of(a) == m);
      CHECK(spec.pair_of(a) == q);
      CHECK(gen.query_action(m, q) == 2 + q);
      CHECK(gen.pair_of(2 + q) == q);
      std::vector<Observation> out;
      spec.observations(a, out);
      REQUIRE(out.size() == 2);  // the two answers about the one pair
      CHECK(out[0] == Observation{-1, q, 0, m});
      CHECK(spec.observation_prior(a, out[1]) == 1.0);
      CHECK(spec.observation_prior(a, Observation{-1, (q + 1) % pairs, 1, m}) == 0.0);
    }
  const auto& first = sc.query_profile[0];
  CHECK(spec.action_name(spec.query_action(1, 0)) ==
        "ask t2: " + sc.items[static_cast<std::size_t>(first.first)] + " or " + sc.items[static_cast<std::size_t>(first.second)] + "?");
  CHECK(spec.pair_of(0) == -1);
  CHECK_THROWS(spec.query_action(1));  // the pair must be named
  CHECK_THROWS(HubModel(testing::irregular_scenario(), Selection::Specific).query_action(1, 0));  // and may not be, with the profile
  // profile_query_action: the profile's rule, drawing the pair by its weights.
  Rng rng(3);
  std::vector<int> asked(static_cast<std::size_t>(pairs), 0);
  const int n = 30000;
  for (int k = 0; k < n; ++k) ++asked[static_cast<std::size_t>(spec.pair_of(spec.profile_query_action(2, rng)))];
  for (int q = 0; q < pairs; ++q) {
    const double p = spec.query_pair_probability(q);
    CHECK(std::abs(asked[static_cast<std::size_t>(q)] - n * p) <= 5 * std::sqrt(n * p * (1 - p)));
  }
}

TEST_CASE("the environment reports the drawn item's utility and the arm's expectation") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel m(sc, Selection::Specific);
  const HubState s = m.grid().state_of(sc.tasks[0]);
  Environment env(m, s, 5);
  for (int k = 0; k < 200; ++k) {
    const StepOutcome o = env.step(0);
    CHECK(o.expected_reward == Approx(1.25));
    CHECK((o.reward == 2.0 || o.reward == 0.5));  // items a or c
    CHECK(o.observation.item != 1);
  }
  const StepOutcome q = env.step(2);
  CHECK(q.reward == -0.1);
  CHECK(q.observation.teacher == 0);
  CHECK_THROWS(env.step(5));
  CHECK_THROWS(env.step(-1));
}
