// The exact product belief against brute-force enumeration of the joint
// posterior over every (utility, arm distributions) state.
#include "belief/product_belief.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "model/environment.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// The joint posterior computed the slow way: the prior of each state times the
// product of the likelihoods of all observations, with the likelihoods written
// out from the paper's definitions (not taken from the model or the belief).
// A teacher of unknown rationality adds its candidate to the state: the
// states are (utility vector, each such teacher's candidate, arms), numbered
// as scenario/grid.h documents (items' levels, then candidates) only to name
// them to the belief.
struct BruteForce {
  const HubModel& m;
  std::vector<HubState> states;
  std::vector<double> weights;
  std::vector<std::vector<double>> betas;  // [state][teacher]

  explicit BruteForce(const HubModel& model) : m(model) {
    const auto& g = m.grid();
    const auto& sc = m.scenario();
    const auto& prior = sc.prior;
    const auto nd = static_cast<std::uint32_t>(g.num_distributions());
    std::uint32_t plain = 1;
    for (const auto& lv : sc.utility_levels) plain *= static_cast<std::uint32_t>(lv.size());
    // Every beta profile: one candidate index per unknown teacher (known ones: 0), first teacher fastest.
    std::vector<std::vector<std::size_t>> profiles{{}};
    for (const auto& t : sc.teachers) {
      std::vector<std::vector<std::size_t>> next;
      const std::size_t n = t.beta_unknown() ? t.beta_candidates.size() : 1;
      for (std::size_t c = 0; c < n; ++c)
        for (auto p : profiles) {
          p.push_back(c);
          next.push_back(p);
        }
      profiles = next;
    }
    for (std::size_t b = 0; b < profiles.size(); ++b)
      for (std::uint32_t u = 0; u < plain; ++u)
        for (std::uint32_t d0 = 0; d0 < nd; ++d0)
          for (std::uint32_t d1 = 0; d1 < nd; ++d1) {
            double w = 1.0;
            for (int i = 0; i < g.num_items(); ++i)
              w *= prior.utility.empty() ? 1.0 : prior.utility[static_cast<std::size_t>(i)][static_cast<std::size_t>(g.level_of(u, i))];
            w *= prior.arms.empty() ? 1.0 : prior.arms[0][d0] * prior.arms[1][d1];
            std::vector<double> beta;
            for (std::size_t t = 0; t < sc.teachers.size(); ++t) {
              const auto& teacher = sc.teachers[t];
              const std::size_t c = profiles[b][t];
              beta.push_back(teacher.beta_unknown() ? teacher.beta_candidates[c] : teacher.beta);
              if (teacher.beta_unknown() && !teacher.beta_prior.empty()) w *= teacher.beta_prior[c];
            }
            // prior.betas "distinct": no two teachers share a beta (known ones included).
            if (prior.betas == BetaProfiles::Distinct)
              for (std::size_t a = 0; a < beta.size(); ++a)
                for (std::size_t c = 0; c < a; ++c)
                  if (beta[a] == beta[c]) w = 0.0;
            states.push_back({static_cast<std::uint32_t>(u + plain * b), {d0, d1}});
            weights.push_back(w);
            betas.push_back(beta);
          }
    normalise();
  }
  void normalise() {
    double t = 0;
    for (double w : weights) t += w;
    for (double& w : weights) w /= t;
  }
  void observe(int action, const Observation& o) {
    const auto& g = m.grid();
    for (std::size_t s = 0; s < states.size(); ++s) {
      double lik;
      if (m.is_arm(action)) {
        lik = g.distributions()(states[s].arms[static_cast<std::size_t>(action)], o.item);
      } else {
        const auto& q = m.scenario().query_profile[static_cast<std::size_t>(o.pair)];
        const double b = betas[s][static_cast<std::size_t>(o.teacher)];
        const double ui = g.utilities()(states[s].utility, q.first), uj = g.utilities()(states[s].utility, q.second);
        const double p_second = std::exp(b * uj) / (std::exp(b * ui) + std::exp(b * uj));
        lik = o.label == 1 ? p_second : 1.0 - p_second;
      }
      weights[s] *= lik;
    }
    normalise();
  }
  double expect(const std::function<double(const HubState&)>& f) const {
    double e = 0;
    for (std::size_t s = 0; s < states.size(); ++s) e += weights[s] * f(states[s]);
    return e;
  }
};

void check_against(const ProductBelief& b, const BruteForce& bf) {
  const auto& g = bf.m.grid();
  constexpr double tol = 1e-12;
  // Every joint probability.
  for (std::size_t s = 0; s < bf.states.size(); ++s) REQUIRE(b.probability(bf.states[s]) == Approx(bf.weights[s]).margin(tol));
  // Marginals of each item's level.
  for (int i = 0; i < g.num_items(); ++i) {
    const Eigen::VectorXd m = b.item_marginal(i);
    for (Eigen::Index l = 0; l < m.size(); ++l)
      CHECK(m[l] == Approx(bf.expect([&](const HubState& s) { return g.level_of(s.utility, i) == l ? 1.0 : 0.0; })).margin(tol));
  }
  // Posterior mean utilities, arm values and their standard deviations.
  const Eigen::VectorXd mu = b.mean_utility();
  for (int i = 0; i < g.num_items(); ++i)
    CHECK(mu[i] == Approx(bf.expect([&](const HubState& s) { return g.utilities()(s.utility, i); })).margin(tol));
  for (int k = 0; k < g.num_arms(); ++k) {
    const double mean = bf.expect([&](const HubState& s) { return g.arm_value(s, k); });
    const double second = bf.expect([&](const HubState& s) { return g.arm_value(s, k) * g.arm_value(s, k); });
    CHECK(b.arm_value_mean(k) == Approx(mean).margin(tol));
    CHECK(b.arm_value_sd(k) == Approx(std::sqrt(std::max(0.0, second - mean * mean))).margin(1e-9));
  }
  // The best arm's value in expectation (what knowing the state would earn).
  CHECK(b.expected_best_value() == Approx(bf.expect([&](const HubState& s) {
                                     double v = g.arm_value(s, 0);
                                     for (int k = 1; k < g.num_arms(); ++k) v = std::max(v, g.arm_value(s, k));
                                     return v;
                                   })).margin(1e-12));
  // MAP state and entropy.
  std::size_t best = 0;
  double h = 0;
  for (std::size_t s = 0; s < bf.states.size(); ++s) {
    if (bf.weights[s] > bf.weights[best] + 1e-15) best = s;
    if (bf.weights[s] > 0) h -= bf.weights[s] * std::log(bf.weights[s]);
  }
  CHECK(b.probability(b.map_state()) == Approx(bf.weights[best]).margin(tol));
  CHECK(b.entropy() == Approx(h).margin(1e-10));
  // Each teacher's beta: posterior probability of each candidate, and the mean.
  for (int t = 0; t < bf.m.num_teachers(); ++t) {
    const auto& teacher = bf.m.scenario().teachers[static_cast<std::size_t>(t)];
    const std::vector<double> values = teacher.beta_unknown() ? teacher.beta_candidates : std::vector<double>{teacher.beta};
    const Eigen::VectorXd marginal = b.beta_marginal(t);
    REQUIRE(marginal.size() == static_cast<Eigen::Index>(values.size()));
    double mean = 0;
    for (std::size_t c = 0; c < values.size(); ++c) {
      double p = 0;
      for (std::size_t s = 0; s < bf.states.size(); ++s) p += bf.betas[s][static_cast<std::size_t>(t)] == values[c] ? bf.weights[s] : 0.0;
      CHECK(marginal[static_cast<Eigen::Index>(c)] == Approx(p).margin(tol));
      mean += p * values[c];
    }
    CHECK(b.mean_beta(t) == Approx(mean).margin(1e-12));
    if (!teacher.beta_unknown()) CHECK(b.mean_beta(t) == teacher.beta);  // exactly
  }
}

}  // namespace

TEST_CASE("the product belief equals the brute-force joint posterior (specific and general)") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::uniform_scenario(), testing::hidden_beta_scenario(),
                             testing::distinct_beta_scenario()}) {
    for (Selection sel : {Selection::Specific, Selection::General}) {
      const HubModel m(sc, sel);
      for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
        INFO("scenario " << sc.name << " seed " << seed);
        Rng pick(seed);
        const HubState truth = m.grid().state_of(sc.tasks[0]);
        Environment env(m, truth, seed + 100);
        ProductBelief b(m);
        BruteForce bf(m);
        check_against(b, bf);
        for (int t = 0; t < 40; ++t) {
          const int a = static_cast<int>(pick.below(static_cast<std::uint64_t>(m.num_actions())));
          const Observation o = env.step(a).observation;
          b.update(a, o);
          bf.observe(a, o);
        }
        check_against(b, bf);
      }
    }
  }
}

TEST_CASE("distinct betas: the prior rules out shared betas, by hand") {
  const Scenario sc = testing::distinct_beta_scenario();
  const HubModel m(sc, Selection::Specific);
  const ProductBelief b(m);
  // Profiles of (t1, t0) with weights 1, 2, 2, 1, 1 (small_scenarios.h): total 7.
  const Eigen::VectorXd t1 = b.beta_marginal(0), t0 = b.beta_marginal(2);
  CHECK(t1[0] == Approx(1.0 / 7));
  CHECK(t1[1] == Approx(4.0 / 7));
  CHECK(t1[2] == Approx(2.0 / 7));
  CHECK(t0[0] == Approx(3.0 / 7));
  CHECK(t0[1] == 0.0);  // t2's known beta, exactly ruled out
  CHECK(t0[2] == Approx(4.0 / 7));
  // The scenario's own prior marginal (what naive and estimate-then-plan read) is the same.
  for (int t : {0, 2}) {
    const std::vector<double> prior = prior_beta_marginal(sc, t);
    for (std::size_t c = 0; c < prior.size(); ++c) CHECK(prior[c] == Approx(b.beta_marginal(t)[static_cast<Eigen::Index>(c)]).margin(1e-15));
  }
  CHECK(prior_mean_beta(sc, 0) == Approx((4.0 * 0.7 + 2.0 * 3.0) / 7));
  CHECK(prior_mean_beta(sc, 2) == Approx(20.0 / 7));
  CHECK(prior_mean_beta(sc, 1) == 2.0);
}

TEST_CASE("an impossible observation throws and leaves the belief unchanged") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel m(sc, Selection::Specific);
  ProductBelief b(m);
  // Items a and b from arm 0 leave only [.5, .5, 0]; item c is then impossible.
  b.update_arm(0, 0);
  b.update_arm(0, 1);
  const Eigen::VectorXd before = b.arm_weights(0);
  CHECK(before[4] == Approx(1.0));  // [.5, .5, 0] is the only distribution left
  CHECK_THROWS_AS(b.update_arm(0, 2), std::domain_error);
  CHECK(b.arm_weights(0) == before);
  CHECK_THROWS_AS(b.update_arm(2, 0), std::out_of_range);
  CHECK_THROWS_AS(b.update_preference(0, 9, 1), std::out_of_range);
}

TEST_CASE("a beta = 0 answer leaves the utility factor exactly unchanged") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel m(sc, Selection::Specific);
  ProductBelief b(m);
  const Eigen::VectorXd before = b.utility_weights();
  b.update_preference(2, 1, 1);
  CHECK((b.utility_weights() - before).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("samples follow the posterior (5 standard errors per utility vector)") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel m(sc, Selection::Specific);
  ProductBelief b(m);
  b.update_preference(1, 0, 1);
  b.update_arm(1, 1);
  Rng rng(17);
  const int n = 50000;
  std::vector<int> counts(m.grid().num_utility_vectors(), 0);
  std::vector<int> arm1(m.grid().num_distributions(), 0);
  for (int k = 0; k < n; ++k) {
    const HubState s = b.sample(rng);
    ++counts[s.utility];
    ++arm1[s.arms[1]];
  }
  for (std::size_t u = 0; u < counts.size(); ++u) {
    const double p = b.utility_weights()[static_cast<Eigen::Index>(u)];
    CHECK(std::abs(counts[u] - n * p) <= 5 * std::sqrt(n * p * (1 - p)) + 1e-9);
  }
  for (std::size_t d = 0; d < arm1.size(); ++d) {
    const double p = b.arm_weights(1)[static_cast<Eigen::Index>(d)];
    CHECK(std::abs(arm1[d] - n * p) <= 5 * std::sqrt(n * p * (1 - p)) + 1e-9);
  }
}

TEST_CASE("the belief stays exact and small on a grid far beyond joint enumeration") {
  // 6 items at 5 levels, 8 arms at resolution 4: 15625 x 126^8 (about 10^21) joint states.
  const Scenario sc = parse_scenario(R"({
    "items": ["i1","i2","i3","i4","i5","i6"], "arms": ["a1","a2","a3","a4","a5","a6","a7","a8"],
    "teachers": [{"beta": 0.5}, {"beta": 4}],
    "grid": {"utility_levels": [0, 1, 2, 3, 4], "arm_resolution": 4},
    "truth": {"utility": [4, 0, 1, 3, 2, 2],
              "arms": [[1,0,0,0,0,0],[0,0.25,0.75,0,0,0],[0,0,0,1,0,0],[0.25,0.25,0.25,0.25,0,0],
                       [0,0,0,0,0.5,0.5],[0,0,0,0,0,1],[0.5,0.5,0,0,0,0],[0,0,0.25,0,0.75,0]]}
  })");
  const HubModel m(sc, Selection::Specific);
  CHECK(m.grid().joint_size() > 9e20);
  ProductBelief b(m);
  Environment env(m, m.grid().state_of(sc.tasks[0]), 4);
  Rng pick(8);
  for (int t = 0; t < 2000; ++t) {
    const int a = static_cast<int>(pick.below(static_cast<std::uint64_t>(m.num_actions())));
    b.update(a, env.step(a).observation);
  }
  CHECK(b.utility_weights().sum() == Approx(1.0).margin(1e-12));
  // After 2000 steps the mode of each arm's factor is its true distribution.
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  CHECK(b.map_state().arms == truth.arms);
  CHECK(b.best_arm() == m.grid().best_arm(truth));
}

namespace {

// P(arm k is best) by enumerating every joint state (any number of arms):
// a tie among n arms gives each of them 1/n, ties judged as the belief does.
std::vector<double> brute_best_arm(const ProductBelief& b) {
  const auto& g = b.model().grid();
  const int k_arms = g.num_arms();
  const auto nd = static_cast<std::uint32_t>(g.num_distributions());
  std::vector<double> out(static_cast<std::size_t>(k_arms), 0.0);
  for (std::uint32_t u = 0; u < g.num_utility_vectors(); ++u) {
    std::vector<std::uint32_t> d(static_cast<std::size_t>(k_arms), 0);
    for (;;) {
      double w = b.utility_weights()[u];
      std::vector<double> v(static_cast<std::size_t>(k_arms));
      for (int k = 0; k < k_arms; ++k) {
        w *= b.arm_weights(k)[d[static_cast<std::size_t>(k)]];
        v[static_cast<std::size_t>(k)] = g.utilities().row(u).dot(g.distributions().row(d[static_cast<std::size_t>(k)]));
      }
      const double top = *std::max_element(v.begin(), v.end());
      int ties = 0;
      for (double x : v) ties += top - x <= ProductBelief::kValueTieTolerance * (1.0 + std::abs(top));
      for (int k = 0; k < k_arms; ++k)
        if (top - v[static_cast<std::size_t>(k)] <= ProductBelief::kValueTieTolerance * (1.0 + std::abs(top)))
          out[static_cast<std::size_t>(k)] += w / ties;
      int k = 0;
      while (k < k_arms && ++d[static_cast<std::size_t>(k)] == nd) d[static_cast<std::size_t>(k++)] = 0;
      if (k == k_arms) break;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the probability that each arm is best equals brute-force enumeration, ties shared") {
  // Four arms on a coarse grid: many exact ties (equal distributions, equal values).
  const Scenario four = parse_scenario(R"({
    "items": ["a", "b", "c"], "arms": ["w", "x", "y", "z"],
    "teachers": [{"beta": 1.0}, {"beta": 0.0}],
    "grid": {"utility_levels": [[0, 1], [0, 1, 2], [1, 2]], "arm_resolution": 2},
    "truth": {"utility": [1, 0, 2], "arms": [[0.5, 0, 0.5], [0, 1, 0], [1, 0, 0], [0, 0.5, 0.5]]}
  })");
  // The same with both teachers' betas hidden: hypotheses that share a utility vector are summed first.
  const Scenario hidden = parse_scenario(R"({
    "items": ["a", "b", "c"], "arms": ["w", "x", "y", "z"],
    "teachers": [{"beta": 1.0, "beta_candidates": [0, 1, 4]}, {"beta": 0.0, "beta_candidates": [0, 1]}],
    "grid": {"utility_levels": [[0, 1], [0, 1, 2], [1, 2]], "arm_resolution": 2},
    "truth": {"utility": [1, 0, 2], "arms": [[0.5, 0, 0.5], [0, 1, 0], [1, 0, 0], [0, 0.5, 0.5]]}
  })");
  // Seven arms: ties among up to seven, integrated by a rule of four nodes.
  const Scenario seven = parse_scenario(R"({
    "items": ["a", "b", "c"], "arms": ["s", "t", "u", "v", "w", "x", "y"],
    "teachers": [{"beta": 1.0}],
    "grid": {"utility_levels": [[0, 1], [0, 2], [1, 2]], "arm_resolution": 2},
    "truth": {"utility": [1, 0, 2], "arms": [[0.5, 0, 0.5], [0, 1, 0], [1, 0, 0], [0, 0.5, 0.5], [0, 0, 1], [0.5, 0.5, 0], [0, 1, 0]]}
  })");
  for (const Scenario& sc : {four, hidden, testing::irregular_scenario(), seven}) {
    const HubModel m(sc, Selection::Specific);
    const HubState truth = m.grid().state_of(sc.tasks[0]);
    Environment env(m, truth, 5);
    Rng pick(6);
    ProductBelief b(m);
    const ValueOrder order(m.grid());
    for (int t = 0; t <= 60; ++t) {
      if (t % 15 == 0) {
        INFO(sc.name << " after " << t << " steps");
        const Eigen::VectorXd p = b.best_arm_probabilities();
        const std::vector<double> want = brute_best_arm(b);
        for (int k = 0; k < m.num_arms(); ++k) CHECK(p[k] == Approx(want[static_cast<std::size_t>(k)]).margin(1e-12));
        CHECK(p.sum() == Approx(1.0).margin(1e-12));
        // The sorted order kept gives the same numbers bit for bit.
        const Eigen::VectorXd cached = b.best_arm_probabilities(&order);
        for (int k = 0; k < m.num_arms(); ++k) CHECK(cached[k] == p[k]);
        CHECK(b.expected_best_value(&order) == b.expected_best_value());
      }
      const int a = static_cast<int>(pick.below(static_cast<std::uint64_t>(m.num_actions())));
      b.update(a, env.step(a).observation);
    }
  }
}

TEST_CASE("the best-arm sweep's pieces give the same numbers in any order of running them") {
  // 5 items x 5 levels: 3,125 utility vectors, four pieces of ProductBelief::kBestArmPiece.
  const Scenario sc = parse_scenario(R"({
    "items": ["a", "b", "c", "d", "e"], "arms": ["x", "y", "z"], "teachers": [{"beta": 1.0}],
    "grid": {"utility_levels": [0, 1, 2, 3, 4], "arm_resolution": 2},
    "truth": {"utility": [4, 0, 2, 1, 3], "arms": [[0.5, 0.5, 0, 0, 0], [0, 0, 0, 0.5, 0.5], [0, 0, 1, 0, 0]]}
  })");
  const HubModel m(sc, Selection::Specific);
  REQUIRE(m.grid().num_utility_vectors() > 3 * ProductBelief::kBestArmPiece);
  Environment env(m, m.grid().state_of(sc.tasks[0]), 8);
  ProductBelief b(m);
  for (int a : {0, 3, 1, 3, 2, 3}) b.update(a, env.step(a).observation);  // pulls and queries (action 3)
  std::size_t pieces = 0;
  const ParallelFor backwards = [&pieces](std::size_t count, const std::function<void(std::size_t)>& body) {
    pieces = count;
    for (std::size_t i = count; i-- > 0;) body(i);
  };
  const Eigen::VectorXd serial = b.best_arm_probabilities();
  const Eigen::VectorXd reversed = b.best_arm_probabilities(nullptr, backwards);
  CHECK(pieces == 4);
  for (int k = 0; k < m.num_arms(); ++k) CHECK(reversed[k] == serial[k]);
  CHECK(serial.sum() == Approx(1.0).margin(1e-12));
}
