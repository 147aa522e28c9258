#include "policy/naive.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/presets.h"
#include "support/small_scenarios.h"

using namespace hublab;

TEST_CASE("Algorithm 1's estimate - computed by hand") {
  const Scenario sc = load_preset("paper-recommendation");  // levels -2..8: u_min = -2, u_max = 8
  const HubModel m(sc, Selection::Specific);
  NaiveData data(3, 3);
  // Arm 0 gave items 0, 0, 2; arm 1 gave item 1; arm 2 was never pulled.
  data.item_counts = {{2, 0, 1}, {0, 1, 0}, {0, 0, 0}};
  // wins[i][j]: answers preferring i to j.
  data.wins = {{0, 3, 3}, {2, 0, 2}, {1, 2, 0}};
  NaiveOptions o;
  o.eps = 1e-6;
  const double beta = 0.5;
  const Estimates e = naive_estimate(data, m, beta, o);
  // P(0>1) = 3/5, P(0>2) = 3/4, P(1>2) = 1/2: the largest gap is Delta_02 = ln 3 / beta,
  // so y = item 2 gets u_min and U(i) = 8/10 * Delta_i2 - 2.
  CHECK(e.utility[2] == Approx(-2.0));
  CHECK(e.utility[0] == Approx(0.8 * std::log(3.0) / beta - 2));
  CHECK(e.utility[1] == Approx(-2.0));
  // Arm values with D^: arm 0 = (2/3, 0, 1/3); arm 1 = (0, 1, 0); arm 2 unseen, uniform.
  CHECK(e.arm_values[0] == Approx(2.0 / 3 * e.utility[0] + 1.0 / 3 * e.utility[2]));
  CHECK(e.arm_values[1] == Approx(-2.0));
  CHECK(e.arm_values[2] == Approx((e.utility[0] + e.utility[1] + e.utility[2]) / 3));

  // The original code's estimator: the sorted pair (0, 2) has exactly one
  // answer preferring its second item, so P(2 > 0) = 1 - eps, the largest gap
  // becomes Delta_20 = logit(1 - eps) / beta, and utilities are rescaled so the
  // best item gets u_max: U(i) = -2 + 10 * Delta_i0 / Delta_20.
  o.estimator = NaiveEstimator::Original;
  const Estimates orig = naive_estimate(data, m, beta, o);
  const double d20 = std::log((1 - 1e-6) / 1e-6) / beta;
  const double d10 = std::log(2.0 / 3.0) / beta;
  CHECK(orig.utility[0] == Approx(-2.0));
  CHECK(orig.utility[2] == Approx(8.0));
  CHECK(orig.utility[1] == Approx(-2.0 + 10.0 * d10 / d20));
}

TEST_CASE("naive explores for T steps with its one teacher - then exploits one arm") {
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  NaiveOptions o;
  o.exploration_steps = 40;
  o.teacher = 2;  // beta 50: near-perfect answers
  NaivePolicy p(PolicyContext{m, 3, 0, 0, nullptr, {}}, o);
  ProductBelief b(m);
  Rng world(4);
  int queries = 0;
  for (int t = 0; t < 40; ++t) {
    const int a = p.act(b);
    REQUIRE((m.is_arm(a) || a == m.query_action(2)));
    queries += !m.is_arm(a);
    p.observe(a, m.sample_observation(truth, a, world));
  }
  CHECK(queries > 5);
  CHECK(queries < 35);
  const int exploit = p.act(b);
  CHECK(m.is_arm(exploit));
  for (int t = 0; t < 20; ++t) {
    CHECK(p.act(b) == exploit);
    p.observe(exploit, m.sample_observation(truth, exploit, world));
  }
}

TEST_CASE("naive with no exploration shows its phase before its first decision") {
  // Found by fuzz_session (naive:T=0): the phase after exploration read estimates not yet made.
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  NaiveOptions o;
  o.exploration_steps = 0;
  o.teacher = 2;
  NaivePolicy p(PolicyContext{m, 3, 0, 0, nullptr, {}}, o);
  const PolicyInsight before = p.inspect();
  CHECK(before.summary == "about to estimate from the 0 exploration steps and exploit the best arm");
  CHECK(before.actions.empty());
  const ProductBelief b(m);
  const int a = p.act(b);
  CHECK(m.is_arm(a));
  const PolicyInsight after = p.inspect();
  CHECK(after.summary.rfind("exploiting " + sc.arms[static_cast<std::size_t>(a)], 0) == 0);
  CHECK(after.actions.size() == 3);
}

TEST_CASE("naive refuses a beta = 0 teacher and pooling without the truth") {
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel m(sc, Selection::Specific);
  NaiveOptions o;
  o.teacher = 0;
  CHECK_THROWS(NaivePolicy(PolicyContext{m, 1, 0, 0, nullptr, {}}, o));
  o.teacher = 1;
  o.pool = true;
  CHECK_THROWS(NaivePolicy(PolicyContext{m, 1, 0, 0, nullptr, {}}, o));
}
