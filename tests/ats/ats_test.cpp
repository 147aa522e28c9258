// ATS on the HUB: the planning model against the HUB model, the history
// posteriors against the product belief, and the planner's root values
// against an exact expectimax over exact beliefs on a tiny HUB.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>

#include "ats/ats_policy.h"
#include "ats/hub_planning_model.h"
#include "ats/leaf_values.h"
#include "belief/history_posteriors.h"
#include "experiment/episode.h"
#include "policy/myopic.h"
#include "registry/policy_registry.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// 2 items at levels {0, 1}, 2 arms that each give one item for sure or the
// other, one teacher: 4 utility vectors x 2 x 2 distributions.
Scenario tiny() {
  return parse_scenario(R"({
    "name": "tiny", "items": ["x", "y"], "arms": ["p", "q"],
    "teachers": [{"name": "t", "beta": 1.5, "cost": 0.2}],
    "discount": 0.9, "steps": 6,
    "grid": {"utility_levels": [[0, 1], [0, 2]], "arm_resolution": 1},
    "truth": {"utility": [1, 0], "arms": [[1, 0], [0, 1]]}
  })");
}

// tiny() with the teacher's rationality unknown: 0 or 1.5 (truly 1.5), prior
// 1:1, so an answer also says how far to trust the next: 8 utility hypotheses.
Scenario tiny_hidden_beta() {
  Scenario sc = tiny();
  sc.name = "tiny-hidden-beta";
  sc.teachers[0].beta_candidates = {0.0, 1.5};
  return parse_scenario(scenario_to_json(sc).dump());
}

// P(o | b, a) by summing over the grid states, the slow way.
double predictive(const HubModel& m, const ProductBelief& b, int action, const Observation& o) {
  double p = 0.0;
  const auto& g = m.grid();
  for (std::uint32_t u = 0; u < g.num_utility_vectors(); ++u)
    for (std::uint32_t d0 = 0; d0 < g.num_distributions(); ++d0)
      for (std::uint32_t d1 = 0; d1 < g.num_distributions(); ++d1) {
        const HubState s{u, {d0, d1}};
        p += b.probability(s) * m.observation_probability(s, action, o);
      }
  return p;
}

std::vector<Observation> observations(const HubModel& m, int action) {
  std::vector<Observation> out;
  if (m.is_arm(action)) {
    for (int i = 0; i < m.grid().num_items(); ++i) out.push_back({i, -1, -1, -1});
  } else {
    for (int t = 0; t < m.num_teachers(); ++t)
      if (m.teacher_of(action) < 0 || m.teacher_of(action) == t)
        for (int q = 0; q < static_cast<int>(m.scenario().query_profile.size()); ++q)
          for (int l = 0; l < 2; ++l) out.push_back({-1, q, l, t});
  }
  return out;
}

double geometric(double g, int n) { return n <= 0 ? 0.0 : (1 - std::pow(g, n)) / (1 - g); }

// The exact value of the planner's expected-backup semantics: V(b, d) =
// max(L(b, d), max_a Q(b, a, d)) below the depth limit, L(b, D) at it, with
// L(b, d) = max_k E_b[v_k] * sum_{i < H - d} gamma^i.
double exact_q(const HubModel& m, const ProductBelief& b, int a, int d, int depth, int h);
double exact_v(const HubModel& m, const ProductBelief& b, int d, int depth, int h) {
  const Eigen::VectorXd v = b.arm_value_means();
  const double leaf = v.maxCoeff() * geometric(m.discount(), h - d);
  if (d == depth) return leaf;
  double best = leaf;
  for (int a = 0; a < m.num_actions(); ++a) best = std::max(best, exact_q(m, b, a, d, depth, h));
  return best;
}
double exact_q(const HubModel& m, const ProductBelief& b, int a, int d, int depth, int h) {
  double q = m.is_arm(a) ? b.arm_value_mean(a) : 0.0 - m.scenario().teachers[static_cast<std::size_t>(m.teacher_of(a))].cost;
  for (const auto& o : observations(m, a)) {
    const double p = predictive(m, b, a, o);
    if (p == 0.0) continue;
    ProductBelief next = b;
    next.update(a, o);
    q += m.discount() * p * exact_v(m, next, d + 1, depth, h);
  }
  return q;
}

// Runs `check` on each small test HUB (irregular levels; hidden betas; the pairs the agent's to choose)
// under both selection modes.
void for_each_small_hub(const std::function<void(const HubModel&)>& check) {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario(), testing::with_agent_choice(testing::hidden_beta_scenario())})
    for (Selection sel : {Selection::Specific, Selection::General}) {
      INFO(sc.name << (sel == Selection::General ? ", general selection" : ", specific selection"));
      const HubModel m(sc, sel);
      check(m);
    }
}

}  // namespace

TEST_CASE("the planning model's observations follow the HUB model's (5 standard errors)") {
  for_each_small_hub([](const HubModel& m) {
    HubPlanningModel pm(m, m.discount());
    ProductBelief b(m);
    pm.set_root_belief(b);
    Rng rng(21);
    const auto particle = pm.sample_particle(rng);
    const HubState s = pm.state(particle);
    for (int a = 0; a < m.num_actions(); ++a) {
      CHECK(pm.generate(particle, a, rng).reward == Approx(m.expected_reward(s, a)).margin(m.selection() == Selection::General && !m.is_arm(a) ? 0.5 : 1e-12));
      std::map<int, int> counts;
      const int n = 40000;
      for (int k = 0; k < n; ++k) ++counts[pm.generate(particle, a, rng).observation];
      for (const auto& o : observations(m, a)) {
        const int code = pm.encode(o);
        CHECK(pm.decode(a, code) == o);
        const double p = m.observation_probability(s, a, o);
        CHECK(std::abs(counts[code] - n * p) <= 5 * std::sqrt(n * p * (1 - p)) + 1e-9);
        // The weight is the likelihood without the state-independent factors (1 for a pull).
        CHECK(pm.observation_weight(particle, a, particle, code) * m.observation_prior(a, o) == Approx(p).margin(1e-12));
      }
    }
  });
}

TEST_CASE("the planning model's tables hold the HUB model's exact values for every utility hypothesis") {
  for_each_small_hub([](const HubModel& m) {
    HubPlanningModel tabulated(m, m.discount());
    HubPlanningModel computed(m, m.discount(), 0.0);  // no tables: every value computed when asked
    const auto& g = m.grid();
    std::vector<std::uint32_t> arms(static_cast<std::size_t>(m.num_arms()));
    for (std::uint32_t v = 0; v < g.num_utility_vectors(); ++v) {
      for (std::size_t k = 0; k < arms.size(); ++k) arms[k] = static_cast<std::uint32_t>((v + 3 * k) % g.num_distributions());
      const auto s = tabulated.add_particle(v, arms.data());
      REQUIRE(computed.add_particle(v, arms.data()) == s);
      const HubState h = tabulated.state(s);
      for (int a = 0; a < m.num_actions(); ++a) {
        if (m.is_arm(a)) {
          CHECK(tabulated.arm_value(s, a) == Approx(m.expected_reward(h, a)).margin(1e-12));
          CHECK(tabulated.arm_value(s, a) == computed.arm_value(s, a));
          continue;
        }
        for (const auto& o : observations(m, a)) {
          const int code = tabulated.encode(o);
          // Bit for bit: the weight times the state-independent factor is the model's likelihood.
          CHECK(tabulated.observation_weight(s, a, s, code) * m.observation_prior(a, o) == m.observation_probability(h, a, o));
          CHECK(tabulated.observation_weight(s, a, s, code) == computed.observation_weight(s, a, s, code));
        }
      }
    }
  });
}

TEST_CASE("history posteriors equal the product belief and give exact predictive probabilities") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario()}) {
  INFO(sc.name);
  const HubModel m(sc, Selection::Specific);
  HistoryPosteriors hp(m);
  ProductBelief b(m);
  hp.reset(0, b);
  Rng rng(5);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  int node = 0;
  for (int step = 1; step <= 25; ++step) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.num_actions())));
    const Observation o = m.sample_observation(truth, a, rng);
    double p = hp.derive(step, node, a, o);
    if (!m.is_arm(a)) p *= m.query_pair_probability(o.pair);
    CHECK(p == Approx(predictive(m, b, a, o)).margin(1e-12));
    b.update(a, o);
    node = step;
    for (int k = 0; k < m.num_arms(); ++k) CHECK(hp.arm_values(node)[k] == Approx(b.arm_value_mean(k)).margin(1e-12));
    CHECK(hp.greedy_arm(node) == b.best_arm());
  }
  }
}

TEST_CASE("ats-posterior's root values equal the exact expectimax on a tiny HUB") {
  for (const Scenario& sc : {tiny(), tiny_hidden_beta(), testing::with_agent_choice(tiny_hidden_beta())})
  for (int depth : {1, 2}) {
    const HubModel m(sc, Selection::Specific);
    INFO(sc.name << " depth " << depth);
    const PolicyFactory f(parse_policy_spec("ats-posterior:queries=30000,c=10000,depth=" + std::to_string(depth)), sc);
    auto policy = f.make(PolicyContext{m, 9, 0, sc.steps, nullptr, {}});
    ProductBelief b(m);
    b.update_arm(0, 0);  // something learned already: the arms differ
    const int action = policy->act(b);
    const PolicyInsight tree = policy->inspect();
    CHECK(tree.kind == "planner");
    int best = 0;
    for (const auto& r : tree.actions) {
      CHECK(r.value == Approx(exact_q(m, b, r.action, 0, depth, sc.steps)).margin(1e-9));
      CHECK(r.visits > 0);
      if (exact_q(m, b, r.action, 0, depth, sc.steps) > exact_q(m, b, best, 0, depth, sc.steps)) best = r.action;
    }
    CHECK(tree.actions.size() == static_cast<std::size_t>(m.num_actions()));
    CHECK(tree.tree_queries == 30000);
    CHECK(!tree.best_path.empty());
    CHECK(tree.best_path.size() <= static_cast<std::size_t>(depth));
    CHECK(action == best);
  }
}

TEST_CASE("myopic takes the action of the best exact one-step lookahead") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario(), testing::with_agent_choice(testing::hidden_beta_scenario())}) {
  INFO(sc.name);
  const HubModel m(sc, Selection::Specific);
  MyopicPolicy myopic(PolicyContext{m, 1, 0, 20, nullptr, {}});
  ProductBelief b(m);
  Rng rng(2);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  for (int step = 0; step < 20; ++step) {
    const int a = myopic.act(b);
    // Q(a) = E r + gamma * sum_o P(o) * max_k E[v_k | o] * G(H - 1), computed the slow way.
    double best_q = -1e300;
    std::vector<double> qs;
    for (int c = 0; c < m.num_actions(); ++c) {
      double q = m.is_arm(c) ? b.arm_value_mean(c) : 0.0 - sc.teachers[static_cast<std::size_t>(m.teacher_of(c))].cost;
      for (const auto& o : observations(m, c)) {
        const double p = predictive(m, b, c, o);
        if (p == 0.0) continue;
        ProductBelief next = b;
        next.update(c, o);
        q += m.discount() * p * next.arm_value_means().maxCoeff() * geometric(m.discount(), 20 - step - 1);
      }
      qs.push_back(q);
      best_q = std::max(best_q, q);
    }
    // The chosen action is a best one (ties are broken at random).
    CHECK(qs[static_cast<std::size_t>(a)] >= best_q - 1e-9);
    const Observation o = m.sample_observation(truth, a, rng);
    b.update(a, o);
    myopic.observe(a, o);
  }
  }
}

TEST_CASE("every ATS variant plays reproducible episodes, betas known or not") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario()})
  for (const char* spec : {"ats:queries=200", "ats:queries=200,rollout=best-arm-particle", "ats:queries=200,rollout=random-arm",
                           "ats:queries=200,rollout=random-action", "ats-general:queries=200", "ats-posterior:queries=200",
                           "ats-posterior:queries=200,reuse=1", "ats:queries=200,gamma=1",
                           "ats:queries=200,rollout=best-arm-particle,belief=particles,particles=500", "myopic"}) {
    INFO(sc.name << " " << spec);
    const PolicyFactory f(parse_policy_spec(spec), sc);
    const auto m = std::make_shared<const HubModel>(sc, f.selection());
    const auto a = run_episode(f, m, sc.tasks[0], 4, 0, 25);
    const auto b = run_episode(f, m, sc.tasks[0], 4, 0, 25);
    CHECK(a.codes == b.codes);
    CHECK(a.codes.size() == 25);
  }
}
