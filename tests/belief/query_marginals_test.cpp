// QueryMarginals gives a query outcome's evidence and posterior means from
// marginals of the parent's weights: checked against brute-force sums over
// every hypothesis, and, inside HistoryPosteriors, against the direct update
// on random trees (hidden betas, chosen pairs, more parents than it keeps).
#include "belief/query_marginals.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "belief/history_posteriors.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// 5 items with 2, 3, 2, 4 and 3 levels (144 utility vectors), teachers of
// beta 0.7 and 2 and one whose beta is one of {0, 1, 4} (432 hypotheses), a
// profile of six pairs in both orders.
Scenario five_item_scenario() {
  return parse_scenario(R"({
    "name": "five-items",
    "items": ["a", "b", "c", "d", "e"],
    "arms": ["left", "right"],
    "teachers": [{"name": "t1", "beta": 0.7, "cost": 0.1}, {"name": "t2", "beta": 2.0, "cost": 0.5},
                 {"name": "tx", "beta": 1.0, "beta_candidates": [0, 1, 4], "beta_prior": [1, 2, 1], "cost": 0.2}],
    "steps": 20,
    "query_profile": [{"pair": ["a", "b"], "weight": 3}, {"pair": ["c", "a"], "weight": 1},
                      {"pair": ["d", "e"], "weight": 2}, {"pair": ["e", "b"], "weight": 1},
                      {"pair": ["b", "d"], "weight": 1}, {"pair": ["c", "e"], "weight": 0.5}],
    "grid": {"utility_levels": [[-1, 2], [0, 1, 4], [0.5, 3], [0, 1, 2, 5], [-2, 0, 2]], "arm_resolution": 2},
    "tasks": [{"name": "t", "utility": [2, 1, 0.5, 5, 0], "arms": [[0.5, 0, 0.5, 0, 0], [0, 0, 0, 0.5, 0.5]]}]
  })");
}

// Relative agreement of two sums of positive terms added in other orders.
void check_close(double got, double want) { CHECK(std::abs(got - want) <= 1e-12 * std::max(1.0, std::abs(want))); }

}  // namespace

TEST_CASE("a query outcome's evidence and means from marginals equal brute-force sums over the hypotheses") {
  const Scenario sc = five_item_scenario();
  const HubModel m(sc, Selection::Specific);
  const HypothesisGrid& grid = m.grid();
  const std::size_t nu = grid.num_utility_vectors();
  REQUIRE(nu == 432);
  // Uneven normalised weights: nothing cancels by symmetry.
  Rng rng(5);
  std::vector<double> w(nu);
  double sum = 0.0;
  for (auto& x : w) sum += (x = 0.05 + static_cast<double>(rng.below(1000)));
  for (auto& x : w) x /= sum;
  QueryMarginals marginals(m);
  REQUIRE(marginals.available());
  QueryMarginals::Summary s;
  marginals.compute(w.data(), s);
  CHECK(s.values.size() == marginals.summary_doubles());
  for (int teacher = 0; teacher < m.num_teachers(); ++teacher)
    for (std::size_t pair = 0; pair < sc.query_profile.size(); ++pair)
      for (int label = 0; label < 2; ++label) {
        const auto& q = sc.query_profile[pair];
        double total = 0.0;
        std::vector<double> moment(5, 0.0);
        for (std::size_t v = 0; v < nu; ++v) {
          const double p = w[v] * m.answers().probability(v, teacher, q.first, q.second, label);
          total += p;
          for (int i = 0; i < 5; ++i) moment[static_cast<std::size_t>(i)] += p * grid.utilities()(static_cast<Eigen::Index>(v), i);
        }
        std::vector<double> mean(5, -99.0);
        check_close(marginals.child(s, teacher, static_cast<int>(pair), label, mean.data()), total);
        for (int i = 0; i < 5; ++i) check_close(mean[static_cast<std::size_t>(i)], moment[static_cast<std::size_t>(i)] / total);
      }
}

TEST_CASE("marginals of a belief concentrated by hand: a coin-flipping teacher, a known item, no weight at all") {
  const Scenario sc = five_item_scenario();
  const HubModel m(sc, Selection::Specific);
  // Only hypotheses where the candidate beta of tx is 0 (its answers a coin) and item a is at its top level.
  const HypothesisGrid& grid = m.grid();
  std::vector<double> w(grid.num_utility_vectors(), 0.0);
  double count = 0.0;
  for (std::size_t v = 0; v < w.size(); ++v)
    if (grid.beta_level_of(v, 2) == 0 && grid.level_of(v, 0) == 1) count += (w[v] = 1.0);
  for (auto& x : w) x /= count;
  QueryMarginals marginals(m);
  QueryMarginals::Summary s;
  marginals.compute(w.data(), s);
  std::vector<double> mean(5, 0.0);
  CHECK(marginals.child(s, 2, 0, 1, mean.data()) == Approx(0.5).epsilon(1e-12));  // a coin, whatever the pair
  CHECK(mean[0] == Approx(2.0).epsilon(1e-12));                                    // a is known to be at 2
  // A sigmoid is never 0, so an outcome is impossible only where no hypothesis has weight: then 0, as directly.
  std::fill(w.begin(), w.end(), 0.0);
  marginals.compute(w.data(), s);
  CHECK(marginals.child(s, 0, 0, 1, mean.data()) == 0.0);
}

TEST_CASE("HistoryPosteriors with summaries matches the direct update on random trees") {
  for (const Scenario& sc : {five_item_scenario(), testing::with_agent_choice(five_item_scenario()), testing::hidden_beta_scenario()}) {
    DYNAMIC_SECTION(sc.name) {
      const HubModel m(sc, Selection::Specific);
      const ProductBelief prior(m);
      const HubState truth = m.grid().state_of(sc.tasks[0]);
      HistoryPosteriors direct(m, std::numeric_limits<double>::infinity(), QuerySummaries::Never);
      HistoryPosteriors summed(m, std::numeric_limits<double>::infinity(), QuerySummaries::Always);
      REQUIRE_FALSE(direct.uses_query_summaries());
      REQUIRE(summed.uses_query_summaries());
      direct.reset(0, prior);
      summed.reset(0, prior);
      // 300 nodes under random parents: far more query parents than the 8 summaries kept, revisited at random.
      Rng rng(31);
      std::vector<int> parent{-1};
      int queries = 0;
      for (int node = 1; node < 300; ++node) {
        int p = static_cast<int>(rng.below(static_cast<std::uint64_t>(node)));
        while (!direct.has(p)) p = parent[static_cast<std::size_t>(p)];
        const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.num_actions())));
        const Observation o = m.sample_observation(truth, a, rng);
        queries += o.is_query();
        const double want = direct.try_derive(node, p, a, o);
        check_close(summed.try_derive(node, p, a, o), want);
        REQUIRE(summed.has(node) == direct.has(node));
        for (int k = 0; k < m.num_arms(); ++k) check_close(summed.arm_values(node)[k], direct.arm_values(node)[k]);
        CHECK(summed.greedy_arm(node) == direct.greedy_arm(node));
        parent.push_back(p);
      }
      CHECK(queries > 100);
    }
  }
}

TEST_CASE("summaries are used where they pay: not on the paper's small grid, on issue 23's 10^5 hypotheses") {
  const HubModel paper(load_preset("paper-recommendation"), Selection::Specific);
  CHECK_FALSE(QueryMarginals(paper).worth_it());
  CHECK_FALSE(HistoryPosteriors(paper).uses_query_summaries());
  nlohmann::json doc = {{"teachers", {{{"name", "noisy"}, {"beta", 0.5}, {"cost", 0.1}}, {{"name", "expert"}, {"beta", 5.0}, {"cost", 0.5}}}},
                        {"items", {"i0", "i1", "i2", "i3", "i4"}},
                        {"arms", {"a0", "a1"}},
                        {"grid", {{"utility_levels", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}, {"arm_resolution", 2}}}};
  const HubModel large(scenario_from_json(doc), Selection::Specific);
  REQUIRE(large.grid().num_utility_vectors() == 100000);
  const QueryMarginals q(large);
  CHECK(q.worth_it());
  // One query action's 20 outcomes directly: 20 passes of |U| (N + 2). The summary: 4 passes over the
  // weights (each summing one axis out), the rest on marginals of 10^4 entries.
  CHECK(q.summary_work() < 6.0 * 100000);
  CHECK(q.child_work() < 10000);
  CHECK(HistoryPosteriors(large).uses_query_summaries());
  CHECK_FALSE(HistoryPosteriors(large, std::numeric_limits<double>::infinity(), QuerySummaries::Never).uses_query_summaries());
}
