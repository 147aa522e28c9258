// The tiger POMDP, the planning field's classic small test problem: a model
// that is not a HUB, for the planner's tests (exact values by expectimax in
// tests/planner) and benchmarks (hublab_bench's sims/s, comparable with other
// libraries' Tiger). examples/tiger writes the same model as a user would.
#pragma once

#include "planner/pomdp_model.h"

namespace hublab::planner {

// The tiger POMDP (Kaelbling, Littman and Cassandra 1998). State 0: tiger
// behind the left door. Actions: 0 listen (-1; hears the tiger's side with
// probability 0.85), 1 open left, 2 open right (+10 without the tiger, -100
// with it; the tiger is then placed afresh and the observation is a coin flip).
struct Tiger {
  using State = int;
  using Observation = int;
  static constexpr double kAccuracy = 0.85;
  int num_actions() const { return 3; }
  double discount() const { return 0.95; }
  bool is_terminal(int) const { return false; }
  static double reward(int s, int a) {
    if (a == 0) return -1.0;
    const bool opened_tiger = (a == 1 && s == 0) || (a == 2 && s == 1);
    return opened_tiger ? -100.0 : 10.0;
  }
  Transition<int, int> generate(int s, int a, Rng& rng) const {
    if (a == 0) {
      const bool correct = rng.bernoulli(kAccuracy);
      return {s, correct ? s : 1 - s, reward(s, a)};
    }
    const int next = static_cast<int>(rng.below(2));
    const int obs = static_cast<int>(rng.below(2));
    return {next, obs, reward(s, a)};
  }
  double observation_weight(int, int a, int next, int o) const {
    if (a != 0) return 0.5;
    return o == next ? kAccuracy : 1.0 - kAccuracy;
  }
};

}  // namespace hublab::planner
