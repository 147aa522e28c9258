// The knowledge gradient: with repeat = 1 it values every action as myopic
// does, up to one constant per decision (so it decides alike); KG(*)'s value of
// two observations, estimated from sampled sequences, matches the exact
// two-step expectation within four standard errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "model/hub_model.h"
#include "registry/policy_registry.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

std::unique_ptr<Policy> make(const std::string& spec, const Scenario& sc, const HubModel& m, int steps) {
  const PolicyFactory f(parse_policy_spec(spec), sc);
  return f.make(PolicyContext{m, 5, 0, steps, nullptr, {}});
}

std::vector<double> values(const Policy& p) {
  std::vector<double> v;
  for (const auto& a : p.inspect().actions) v.push_back(a.value);
  return v;
}

// Every observation of action a with its predictive probability under b, the slow way (over every grid state).
std::vector<std::pair<Observation, double>> outcomes(const HubModel& m, const ProductBelief& b, int a) {
  std::vector<Observation> all;
  if (m.is_arm(a)) {
    for (int i = 0; i < m.grid().num_items(); ++i) all.push_back({i, -1, -1, -1});
  } else {
    for (int t = 0; t < m.num_teachers(); ++t)
      for (int q = 0; q < static_cast<int>(m.scenario().query_profile.size()); ++q)
        for (int l = 0; l < 2; ++l) all.push_back({-1, q, l, t});
  }
  std::vector<std::pair<Observation, double>> out;
  const auto& g = m.grid();
  for (const auto& o : all) {
    double p = 0.0;
    for (std::uint32_t u = 0; u < g.num_utility_vectors(); ++u)
      for (std::uint32_t d0 = 0; d0 < g.num_distributions(); ++d0)
        for (std::uint32_t d1 = 0; d1 < g.num_distributions(); ++d1) {
          const HubState s{u, {d0, d1}};
          p += b.probability(s) * m.observation_probability(s, a, o);
        }
    if (p > 0.0) out.push_back({o, p});
  }
  return out;
}

}  // namespace

TEST_CASE("kg with one observation values each action as myopic does, up to one constant") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario(), testing::with_agent_choice(testing::hidden_beta_scenario())}) {
    INFO(sc.name);
    const HubModel m(sc, Selection::Specific);
    auto kg = make("kg", sc, m, 30);
    auto myopic = make("myopic", sc, m, 30);
    ProductBelief b(m);
    const HubState truth = m.grid().state_of(sc.tasks[0]);
    Rng world(8);
    for (int step = 0; step < 12; ++step) {
      const int a = kg->act(b);
      myopic->act(b);
      const std::vector<double> k = values(*kg), y = values(*myopic);
      REQUIRE(k.size() == y.size());
      for (std::size_t i = 1; i < k.size(); ++i) CHECK(k[i] - y[i] == Approx(k[0] - y[0]).margin(1e-9));
      const Observation o = m.sample_observation(truth, a, world);
      b.update(a, o);
      kg->observe(a, o);
      myopic->observe(a, o);
    }
  }
}

TEST_CASE("KG(*)'s value of two observations matches the exact two-step expectation") {
  // irregular_scenario has 2 arms: the brute force enumerates states with two arm distributions.
  const Scenario sc = testing::hidden_beta_scenario();
  const HubModel m(sc, Selection::Specific);
  ProductBelief b(m);
  b.update_arm(0, 0);
  const int samples = 4000, steps = 20;
  auto kg = make("kg:repeat=2,samples=" + std::to_string(samples), sc, m, steps);
  kg->act(b);
  const std::vector<double> q = values(*kg);
  const double g = m.discount(), weight = g * discounted_steps(g, steps - 1);
  const double now = b.arm_value_means().maxCoeff();
  for (int a = 0; a < m.num_actions(); ++a) {
    INFO("action " << a);
    // Exact: nu_1, and nu_2 with the spread of max_k mu_k after two outcomes (for the sampling error).
    double nu1 = 0.0, mean2 = 0.0, second2 = 0.0;
    for (const auto& [o1, p1] : outcomes(m, b, a)) {
      ProductBelief b1 = b;
      b1.update(a, o1);
      nu1 += p1 * b1.arm_value_means().maxCoeff();
      for (const auto& [o2, p2] : outcomes(m, b1, a)) {
        ProductBelief b2 = b1;
        b2.update(a, o2);
        const double v = b2.arm_value_means().maxCoeff();
        mean2 += p1 * p2 * v;
        second2 += p1 * p2 * v * v;
      }
    }
    nu1 -= now;
    const double nu2 = (mean2 - now) / 2.0;  // per observation
    const double se = std::sqrt(std::max(0.0, second2 - mean2 * mean2) / samples) / 2.0;
    const double reward = m.is_arm(a) ? b.arm_value_mean(a) : 0.0 - sc.teachers[static_cast<std::size_t>(m.teacher_of(a))].cost;
    // Q = r + W max(nu_1, nu_2 estimated): within 4 standard errors of the exact value's (nu_1 is exact).
    const double exact = reward + weight * std::max(nu1, nu2);
    CHECK(std::abs(q[static_cast<std::size_t>(a)] - exact) <= weight * 4.0 * se + 1e-9);
  }
}
