// The stock leaf estimators and POMCP settings on the tiger problem, and the
// model concept's requirements.
#include "planner/leaf_estimators.h"
#include "planner/pomcpow.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "ats/hub_planning_model.h"
#include "planner/tiger_pomdp.h"

using namespace hublab;
using namespace hublab::planner;

namespace {

// Models that each miss one requirement.
struct NoEquality : Tiger {
  struct Observation {
    int side = 0;
  };
  Transition<int, Observation> generate(int, int, Rng&) const { return {}; }
  double observation_weight(int, int, int, const Observation&) const { return 1.0; }
};
struct NoDefaultObservation : Tiger {
  struct Observation {
    explicit Observation(int s) : side(s) {}
    int side;
    bool operator==(const Observation&) const = default;
  };
  Transition<int, Observation> generate(int, int, Rng&) const { return {0, Observation(0), 0.0}; }
  double observation_weight(int, int, int, const Observation&) const { return 1.0; }
};
struct NoDiscount {
  using State = int;
  using Observation = int;
  int num_actions() const { return 1; }
  bool is_terminal(int) const { return false; }
  Transition<int, int> generate(int, int, Rng&) const { return {}; }
  double observation_weight(int, int, int, int) const { return 1.0; }
};

}  // namespace

TEST_CASE("the model concept states every requirement") {
  STATIC_REQUIRE(GenerativePomdp<Tiger>);
  STATIC_REQUIRE(GenerativePomdp<HubPlanningModel>);
  STATIC_REQUIRE_FALSE(GenerativePomdp<NoEquality>);
  STATIC_REQUIRE_FALSE(GenerativePomdp<NoDefaultObservation>);
  STATIC_REQUIRE_FALSE(GenerativePomdp<NoDiscount>);
}

TEST_CASE("a random rollout is worth the mean random return for the depth left") {
  // On the tiger problem every state earns (-1 + 10 - 100) / 3 per random step.
  const Tiger tiger;
  RandomRolloutLeaf<Tiger> rollout(tiger);
  Rng rng(17);
  const int depth = 6, n = 40000;
  double sum = 0.0, sum2 = 0.0;
  const int label = 0;
  for (int i = 0; i < n; ++i) {
    const double v = rollout.estimate(i % 2, Leaf<int>{1, 0, 0, &label, depth}, rng);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  const double exact = -91.0 / 3.0 * (1.0 - std::pow(0.95, depth)) / (1.0 - 0.95);
  INFO("mean " << mean << " exact " << exact << " se " << se);
  CHECK(std::abs(mean - exact) < 4.0 * se);  // 4 standard errors: fails by chance once in 16,000 runs
  // max_steps caps the rollout; no depth left is worth 0.
  RandomRolloutLeaf<Tiger> one_step(tiger, 1);
  double one = 0.0;
  for (int i = 0; i < n; ++i) one += one_step.estimate(0, Leaf<int>{1, 0, 0, &label, depth}, rng);
  CHECK(one / n == Approx(-91.0 / 3.0).margin(4.0 * 49.5 / std::sqrt(n)));  // sd of one step's reward: 49.5
  CHECK(rollout.estimate(0, Leaf<int>{1, 0, 0, &label, 0}, rng) == 0.0);
}

TEST_CASE("a value-function leaf returns the function of the state and depth left") {
  ValueFunctionLeaf<Tiger> value([](int s, int depth_left) { return 100.0 * s + depth_left; });
  Rng rng(1);
  const int label = 0;
  CHECK(value.estimate(1, Leaf<int>{1, 0, 0, &label, 7}, rng) == 107.0);
  ZeroLeaf<Tiger> zero;
  CHECK(zero.estimate(1, Leaf<int>{1, 0, 0, &label, 7}, rng) == 0.0);
}

TEST_CASE("POMCP settings with random rollouts listen first on the tiger problem") {
  const Tiger tiger;
  PomcpowOptions o = pomcp_options();
  o.tree_queries = 20000;
  o.max_depth = 10;
  o.ucb_c = 100.0;
  o.seed = 5;
  Pomcpow<Tiger> planner(tiger, o);
  RandomRolloutLeaf<Tiger> rollout(tiger);
  const int action = planner.plan([](Rng& rng) { return static_cast<int>(rng.below(2)); }, rollout);
  const TreeSummary t = planner.summary();
  REQUIRE(t.root.size() == 3);  // no action widening: every action from the first visit
  CHECK(action == 0);
  // Without observation widening each (action, observation) has its own node: two per action at most.
  CHECK(t.observation_nodes <= 1 + 2 * t.action_nodes);
}
