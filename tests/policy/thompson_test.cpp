// Thompson sampling: it pulls each arm with the posterior probability that the
// arm is best (its defining property), checked against the exact
// best_arm_probabilities with a tolerance of four standard errors; a world
// where one arm is best in every state gets that arm every time; it never asks.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "model/hub_model.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// How often Thompson sampling pulls each arm from one belief, over n decisions.
std::vector<double> pull_frequencies(const Scenario& sc, const ProductBelief& b, const HubModel& m, int n) {
  const PolicyFactory f(parse_policy_spec("thompson"), sc);
  auto p = f.make(PolicyContext{m, 17, 0, n, nullptr, {}});
  std::vector<double> freq(static_cast<std::size_t>(m.num_arms()), 0.0);
  for (int i = 0; i < n; ++i) {
    const int a = p->act(b);
    REQUIRE(m.is_arm(a));  // it never asks
    freq[static_cast<std::size_t>(a)] += 1.0 / n;
  }
  return freq;
}

}  // namespace

TEST_CASE("thompson pulls each arm with the posterior probability that it is best") {
  const int n = 20000;
  for (const Scenario& sc : {load_preset("paper-recommendation"), testing::irregular_scenario(), testing::hidden_beta_scenario()}) {
    INFO(sc.name);
    const HubModel m(sc, Selection::Specific);
    ProductBelief b(m);
    // A belief away from the prior: a few pulls and answers from the first task's world.
    const HubState truth = m.grid().state_of(sc.tasks.front());
    Rng world(5);
    for (int t = 0; t < 6; ++t) {
      const int a = t % m.num_actions();
      b.update(a, m.sample_observation(truth, a, world));
    }
    const Eigen::VectorXd exact = b.best_arm_probabilities();
    const std::vector<double> freq = pull_frequencies(sc, b, m, n);
    for (int k = 0; k < m.num_arms(); ++k) {
      const double p = exact[k];
      INFO("arm " << k << ": exact " << p << ", drawn " << freq[static_cast<std::size_t>(k)]);
      CHECK(std::abs(freq[static_cast<std::size_t>(k)] - p) <= 4.0 * std::sqrt(p * (1.0 - p) / n) + 1e-9);
    }
  }
}

TEST_CASE("thompson pulls the arm that is best in every world the belief allows") {
  // Arm x always draws item a (utility 5 or 6), arm y always item b (0 or 1): x is best in every state.
  const Scenario sc = parse_scenario(R"({"name": "one-best", "items": ["a", "b"], "arms": ["x", "y"], "teachers": [{"beta": 1}],
    "grid": {"utility_levels": [[5, 6], [0, 1]], "arm_distributions": [[1, 0], [0, 1]]},
    "prior": {"arms": [[1, 0], [0, 1]]}, "truth": {"utility": [5, 0], "arms": [[1, 0], [0, 1]]}})");
  const HubModel m(sc, Selection::Specific);
  const ProductBelief b(m);
  const std::vector<double> freq = pull_frequencies(sc, b, m, 500);
  CHECK(freq[0] == Approx(1.0));
  CHECK(b.best_arm_probabilities()[0] == Approx(1.0));
}
