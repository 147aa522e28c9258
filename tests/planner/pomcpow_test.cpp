// POMCPOW on a POMDP that is not a HUB (the tiger problem), against exact
// finite-horizon values computed by expectimax over beliefs.
#include "planner/pomcpow.h"

#include <catch2/catch.hpp>
#include <tuple>
#include <cmath>
#include <vector>

#include "planner/leaf_estimators.h"
#include "planner/tiger_pomdp.h"

using namespace hublab;
using namespace hublab::planner;

namespace {

// P(tiger left) after observation o of action a from belief p, and P(o).
std::pair<double, double> update(double p, int a, int o) {
  if (a != 0) return {0.5, 0.5};
  const double left = p * (o == 0 ? Tiger::kAccuracy : 1 - Tiger::kAccuracy);
  const double right = (1 - p) * (o == 1 ? Tiger::kAccuracy : 1 - Tiger::kAccuracy);
  return {left / (left + right), left + right};
}

double expected_reward(double p, int a) { return p * Tiger::reward(0, a) + (1 - p) * Tiger::reward(1, a); }

// Exact Q_d(p, a) and V_d(p) of the horizon-d problem (value 0 beyond it).
double exact_v(double p, int d);
double exact_q(double p, int a, int d) {
  double q = expected_reward(p, a);
  if (d > 1)
    for (int o = 0; o < 2; ++o) {
      const auto [next, prob] = update(p, a, o);
      q += 0.95 * prob * exact_v(next, d - 1);
    }
  return q;
}
double exact_v(double p, int d) {
  double best = -1e300;
  for (int a = 0; a < 3; ++a) best = std::max(best, exact_q(p, a, d));
  return best;
}

// A leaf worth 0 (the finite horizon), which also knows each node's belief,
// so that it can supply exact rewards and observation probabilities: each
// node's P(tiger left) and the probability of the observation that created it
// are the estimator's payload, kept in the tree's nodes.
struct TigerNode {
  double belief = 0.5;
  double probability = 1.0;
};

class TigerLeaf : public LeafEstimator<int, int, TigerNode> {
 public:
  bool exact = false;
  double estimate(const int&, const Leaf<int, TigerNode>& leaf, Rng&) override {
    if (leaf.parent >= 0) std::tie(leaf.data->belief, leaf.data->probability) = update(leaf.parent_data->belief, leaf.action, *leaf.observation);
    return 0.0;
  }
  void clear(TigerNode& root) override { root = TigerNode{}; }
  bool has_node_rewards() const override { return exact; }
  double node_reward(const TigerNode& node, int action) override { return expected_reward(node.belief, action); }
  bool has_observation_probabilities() const override { return exact; }
  double observation_probability(const TigerNode& node) override { return node.probability; }
};

// Planners whose nodes hold the TigerLeaf's payload.
template <class Model = Tiger>
using TigerPlanner = Pomcpow<Model, SampledBackup, TigerNode>;

double root_q(const TreeSummary& t, int action) {
  for (const auto& r : t.root)
    if (r.action == action) return r.q;
  return std::nan("");
}

int sample_uniform_tiger(Rng& rng) { return static_cast<int>(rng.below(2)); }

PomcpowOptions tiger_options(int queries, int depth) {
  PomcpowOptions o;
  o.tree_queries = queries;
  o.max_depth = depth;
  return o;
}

}  // namespace

TEST_CASE("pomcpow with expected backups reproduces the exact expectimax values of the tiger problem") {
  for (int depth : {1, 2, 3}) {
    INFO("depth " << depth);
    const Tiger tiger;
    PomcpowOptions o = tiger_options(20000, depth);
    o.ucb_c = 1000.0;  // explore widely, so that every branch of the horizon is built
    o.seed = 3;
    Pomcpow<Tiger, ExpectedBackup, TigerNode> planner(tiger, o);
    TigerLeaf leaf;
    leaf.exact = true;
    const int action = planner.plan(sample_uniform_tiger, leaf);
    const TreeSummary t = planner.summary();
    int best = 0;
    for (int a = 0; a < 3; ++a) {
      // Every branch of the horizon is generated: the values are exact.
      CHECK(root_q(t, a) == Approx(exact_q(0.5, a, depth)).margin(1e-9));
      if (exact_q(0.5, a, depth) > exact_q(0.5, best, depth)) best = a;
    }
    CHECK(action == best);
  }
  // Listening first is optimal at depth 3 (and not at depth 1, where nothing is learned in time).
  CHECK(exact_q(0.5, 0, 3) > exact_q(0.5, 1, 3));
}

TEST_CASE("pomcpow's sampled root values approach the exact ones as queries grow") {
  const Tiger tiger;
  const int depth = 3;
  std::vector<double> errors;
  for (int queries : {300, 3000, 60000}) {
    PomcpowOptions o = tiger_options(queries, depth);
    o.ucb_c = 100.0;
    o.seed = 11;
    TigerPlanner<> planner(tiger, o);
    TigerLeaf leaf;
    const int action = planner.plan(sample_uniform_tiger, leaf);
    const double q_listen = root_q(planner.summary(), 0);
    errors.push_back(std::abs(q_listen - exact_q(0.5, 0, depth)));
    if (queries == 60000) CHECK(action == 0);
  }
  INFO("errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  CHECK(errors[2] < errors[0]);
  // Within 2% of the reward range (110) after 60000 queries.
  CHECK(errors[2] < 2.2);
}

TEST_CASE("POMCP's descent along the generated observation reaches the exact values too") {
  // follow_generated changes which child and state a simulation continues
  // with, not what the values estimate: both descents must approach expectimax.
  const Tiger tiger;
  const int depth = 3;
  for (const bool follow : {false, true}) {
    INFO("follow_generated " << follow);
    std::vector<double> errors;
    for (int queries : {300, 3000, 60000}) {
      PomcpowOptions o = pomcp_options(tiger_options(queries, depth));
      o.follow_generated = follow;
      o.ucb_c = 100.0;
      o.seed = 11;
      TigerPlanner<> planner(tiger, o);
      TigerLeaf leaf;
      const int action = planner.plan(sample_uniform_tiger, leaf);
      errors.push_back(std::abs(root_q(planner.summary(), 0) - exact_q(0.5, 0, depth)));
      if (queries == 60000) CHECK(action == 0);
    }
    INFO("errors " << errors[0] << " " << errors[1] << " " << errors[2]);
    CHECK(errors[2] < errors[0]);
    CHECK(errors[2] < 2.2);  // within 2% of the reward range, as POMCPOW's own descent above
  }
}

TEST_CASE("pomcpow options: widening, final criterion, budget, default action and inspection") {
  const Tiger tiger;
  TigerLeaf leaf;
  PomcpowOptions o = tiger_options(500, 2);
  o.final_criterion = FinalCriterion::MaxTries;
  TigerPlanner<> planner(tiger, o);
  const int action = planner.plan(sample_uniform_tiger, leaf);
  const TreeSummary t = planner.summary();
  CHECK(t.queries == 500);
  int most = 0;
  for (const auto& r : t.root)
    if (r.visits > most) most = r.visits;
  for (const auto& r : t.root)
    if (r.action == action) CHECK(r.visits == most);
  CHECK_FALSE(t.best_path.empty());
  CHECK(t.best_path.front() == action);

  // A memory budget stops the search early.
  o.max_observation_nodes = 10;
  TigerPlanner<> small(tiger, o);
  small.plan(sample_uniform_tiger, leaf);
  CHECK(small.summary().observation_nodes <= 11);
  CHECK(small.summary().queries < 500);

  // A clock-bounded search stops when its budget is spent.
  double now = 0.0;
  o = PomcpowOptions{};
  o.max_time = 1.0;
  o.clock = [&now] { return now += 0.1; };
  o.clock_check_interval = 1;
  TigerPlanner<> timed(tiger, o);
  timed.plan(sample_uniform_tiger, leaf);
  CHECK(timed.summary().queries < 20);

  // A failing model gives the default action, or rethrows without one.
  struct Failing : Tiger {
    Transition<int, int> generate(int, int, Rng&) const { throw std::runtime_error("model failure"); }
  };
  const Failing failing;
  o = PomcpowOptions{};
  o.default_action = 2;
  TigerPlanner<Failing> fallback(failing, o);
  CHECK(fallback.plan(sample_uniform_tiger, leaf) == 2);
  o.default_action = -1;
  TigerPlanner<Failing> rethrow(failing, o);
  CHECK_THROWS_AS(rethrow.plan(sample_uniform_tiger, leaf), std::runtime_error);
  CHECK_THROWS_AS(Pomcpow<Tiger>(tiger, [] { PomcpowOptions x; x.max_time = 1; return x; }()), std::invalid_argument);
}

TEST_CASE("tree reuse keeps the subtree of the step taken") {
  const Tiger tiger;
  TigerLeaf leaf;
  PomcpowOptions o = tiger_options(2000, 3);
  o.reuse_tree = true;
  TigerPlanner<> planner(tiger, o);
  planner.plan(sample_uniform_tiger, leaf);
  const TreeSummary before = planner.summary();
  planner.advance(0, 1);  // listened, heard right
  const TreeSummary kept = planner.summary();
  // The new root's payload moved with it: the belief after hearing the tiger on the right.
  CHECK(planner.tree().payload(planner.tree().root()).belief == Approx(0.15));
  // Only the subtree below (listen, right) is kept: the rest is dropped.
  CHECK(kept.observation_nodes > 1);
  CHECK(kept.observation_nodes < before.observation_nodes);
  REQUIRE_FALSE(kept.root.empty());
  planner.plan(sample_uniform_tiger, leaf);
  const TreeSummary after = planner.summary();
  CHECK(after.observation_nodes > kept.observation_nodes);  // grown on top of the kept tree
  for (const auto& k : kept.root) {
    bool found = false;
    for (const auto& a : after.root)
      if (a.action == k.action) {
        found = true;
        CHECK(a.visits >= k.visits);  // the kept visits are still there
      }
    CHECK(found);
  }
  planner.advance(1, 7);  // an observation never generated: start afresh
  planner.plan(sample_uniform_tiger, leaf);
  CHECK(planner.summary().observation_nodes <= 2001);
}
