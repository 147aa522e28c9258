// A new model for hublab's planner: the tiger problem (Kaelbling, Littman and
// Cassandra 1998), complete in this file, planned with POMCPOW and printed.
//
// A tiger is behind the left or the right door. Listening costs 1 and hears
// the tiger's side correctly with probability 0.85; opening the tiger's door
// costs 100, the other door earns 10, and then the tiger is placed afresh.
// Everything the planner needs of a model is below (planner/pomdp_model.h lists it).
#include <hublab/hublab.h>

#include <cstdio>

namespace {

using hublab::Rng;
using hublab::planner::Transition;

struct Tiger {
  using State = int;        // 0: tiger left, 1: tiger right
  using Observation = int;  // the side heard (after opening: a coin flip)
  int num_actions() const { return 3; }  // 0 listen, 1 open left, 2 open right
  double discount() const { return 0.95; }
  bool is_terminal(State) const { return false; }
  Transition<State, Observation> generate(State s, int a, Rng& rng) const {
    if (a == 0) return {s, rng.bernoulli(0.85) ? s : 1 - s, -1.0};
    const double reward = (a == 1) == (s == 0) ? -100.0 : 10.0;
    const State next = static_cast<State>(rng.below(2));
    return {next, static_cast<Observation>(rng.below(2)), reward};
  }
  // Z(o | s, a, s'): how likely the observation is, for the particle weights.
  double observation_weight(State, int a, State next, Observation o) const {
    if (a != 0) return 0.5;
    return o == next ? 0.85 : 0.15;
  }
};

const char* kActions[] = {"listen", "open left", "open right"};

}  // namespace

int main() {
  using namespace hublab::planner;
  const Tiger tiger;
  PomcpowOptions options = pomcp_options();  // POMCP: every action, every observation its own node
  options.tree_queries = 20000;
  options.max_depth = 10;
  options.ucb_c = 100.0;
  options.seed = 1;
  Pomcpow<Tiger> planner(tiger, options);
  RandomRolloutLeaf<Tiger> rollout(tiger);
  const auto uniform = [](Rng& rng) { return static_cast<int>(rng.below(2)); };  // the root belief: either side
  const int action = planner.plan(uniform, rollout);
  for (const RootActionStats& a : planner.summary().root)
    std::printf("%-10s Q = %8.2f after %5d simulations\n", kActions[a.action], a.q, a.visits);
  std::printf("best action: %s\n", kActions[action]);
  return action == 0 ? 0 : 1;  // listening first is optimal
}
