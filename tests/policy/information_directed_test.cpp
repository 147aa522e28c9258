// Information-directed sampling against its definition computed the slow way:
// each action's regret and information about the best arm by enumerating the
// grid's states, the information ratio minimised over every pair of actions
// and a fine grid of mixing weights; and a world where one arm is best in
// every state, where it pulls that arm for sure.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "model/hub_model.h"
#include "registry/policy_registry.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// States of a 2-arm grid with their posterior weight.
std::vector<std::pair<HubState, double>> states(const HubModel& m, const ProductBelief& b) {
  std::vector<std::pair<HubState, double>> out;
  const auto& g = m.grid();
  for (std::uint32_t u = 0; u < g.num_utility_vectors(); ++u)
    for (std::uint32_t d0 = 0; d0 < g.num_distributions(); ++d0)
      for (std::uint32_t d1 = 0; d1 < g.num_distributions(); ++d1) {
        const HubState s{u, {d0, d1}};
        if (const double w = b.probability(s); w > 0.0) out.push_back({s, w});
      }
  return out;
}

// P(A* = k) over states, ties shared.
std::vector<double> best_arm(const HubModel& m, const std::vector<std::pair<HubState, double>>& ss) {
  std::vector<double> p(static_cast<std::size_t>(m.num_arms()), 0.0);
  for (const auto& [s, w] : ss) {
    double best = -1e300;
    for (int k = 0; k < m.num_arms(); ++k) best = std::max(best, m.grid().arm_value(s, k));
    std::vector<int> ties;
    for (int k = 0; k < m.num_arms(); ++k)
      if (best - m.grid().arm_value(s, k) <= 1e-9 * (1.0 + std::abs(best))) ties.push_back(k);
    for (int k : ties) p[static_cast<std::size_t>(k)] += w / static_cast<double>(ties.size());
  }
  return p;
}

double entropy(const std::vector<double>& p) {
  double h = 0.0;
  for (double x : p)
    if (x > 0.0) h -= x * std::log(x);
  return h;
}

}  // namespace

TEST_CASE("ids draws from a mix of least information ratio, against the definition computed the slow way") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario()}) {
    INFO(sc.name);
    const HubModel m(sc, Selection::Specific);
    const PolicyFactory f(parse_policy_spec("ids"), sc);
    auto ids = f.make(PolicyContext{m, 3, 0, 40, nullptr, {}});
    ProductBelief b(m);
    const HubState truth = m.grid().state_of(sc.tasks[0]);
    Rng world(4);
    for (int step = 0; step < 8; ++step) {
      const int chosen = ids->act(b);
      const auto ss = states(m, b);
      double best_value = 0.0;
      for (const auto& [s, w] : ss) {
        double v = -1e300;
        for (int k = 0; k < m.num_arms(); ++k) v = std::max(v, m.grid().arm_value(s, k));
        best_value += w * v;
      }
      const double h = entropy(best_arm(m, ss));
      std::vector<double> regret, gain;
      for (int a = 0; a < m.num_actions(); ++a) {
        double reward = 0.0;
        for (const auto& [s, w] : ss) reward += w * m.expected_reward(s, a);
        regret.push_back(best_value - reward);
        // I(A*; Y) by the joint of outcome and state.
        std::vector<Observation> os;
        m.observations(a, os);
        double h_after = 0.0;
        for (const auto& o : os) {
          std::vector<std::pair<HubState, double>> post;
          double py = 0.0;
          for (const auto& [s, w] : ss) {
            const double p = w * m.observation_probability(s, a, o);
            if (p > 0.0) post.push_back({s, p});
            py += p;
          }
          if (py <= 0.0) continue;
          for (auto& [s, w] : post) w /= py;
          h_after += py * entropy(best_arm(m, post));
        }
        gain.push_back(std::max(0.0, h - h_after));
      }
      // The policy's mix, and its ratio.
      const PolicyInsight in = ids->inspect();
      REQUIRE(in.kind == "sampling");
      double d = 0.0, g = 0.0;
      for (const auto& r : in.actions) {
        d += r.value * regret[static_cast<std::size_t>(r.action)];
        g += r.value * gain[static_cast<std::size_t>(r.action)];
      }
      CHECK(in.actions[static_cast<std::size_t>(chosen)].value > 0.0);
      REQUIRE(g > 0.0);
      const double ratio = d * d / g;
      // No pair and weight (on a grid of 2,001) does better.
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < regret.size(); ++i)
        for (std::size_t j = i; j < regret.size(); ++j)
          for (int k = 0; k <= 2000; ++k) {
            const double q = k / 2000.0;
            const double gq = q * gain[i] + (1 - q) * gain[j];
            if (gq <= 0.0) continue;
            const double dq = q * regret[i] + (1 - q) * regret[j];
            best = std::min(best, dq * dq / gq);
          }
      CHECK(ratio <= best * (1 + 1e-9) + 1e-12);
      const Observation o = m.sample_observation(truth, chosen, world);
      b.update(chosen, o);
      ids->observe(chosen, o);
    }
  }
}

TEST_CASE("ids pulls, for sure, an arm that is best in every world the belief allows") {
  const Scenario sc = parse_scenario(R"({"name": "one-best", "items": ["a", "b"], "arms": ["x", "y"], "teachers": [{"beta": 1}],
    "grid": {"utility_levels": [[5, 6], [0, 1]], "arm_distributions": [[1, 0], [0, 1]]},
    "prior": {"arms": [[1, 0], [0, 1]]}, "truth": {"utility": [5, 0], "arms": [[1, 0], [0, 1]]}})");
  const HubModel m(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec("ids"), sc);
  auto ids = f.make(PolicyContext{m, 3, 0, 40, nullptr, {}});
  const ProductBelief b(m);
  for (int i = 0; i < 50; ++i) CHECK(ids->act(b) == 0);
  CHECK(ids->inspect().actions[0].value == 1.0);
}
