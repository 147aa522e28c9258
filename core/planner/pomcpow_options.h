// Every option of the POMCPOW planner, with POMCPOW.jl's defaults (the backup
// rule, a compile-time choice, is in planner/backups.h).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace hublab::planner {

// How the action to take is chosen from the root's children once search ends.
enum class FinalCriterion {
  MaxQ,      // the highest estimated value Q (POMCPOW.jl's default)
  MaxTries,  // the most visited
};

struct PomcpowOptions {
  // Simulations (tree queries) per plan() call.
  int tree_queries = 1000;
  // Wall-clock budget per plan() call in seconds, read through `clock`; infinite by default.
  double max_time = std::numeric_limits<double>::infinity();
  // The clock for max_time: seconds since any fixed origin. core/ has no clock of
  // its own (it also runs in the browser), so the caller provides one.
  std::function<double()> clock;
  // Read the clock every this many queries (clocks are not free).
  int clock_check_interval = 32;
  // Largest tree depth (POMCPOW.jl: typemax(Int)). The depth is further
  // limited to ceil(log(eps) / log(gamma)) when gamma < 1, as in POMCPOW.jl.
  int max_depth = std::numeric_limits<int>::max();
  double eps = 0.01;
  // Exploration constant of the UCB criterion Q + c sqrt(log N(h) / N(ha)), on raw values.
  double ucb_c = 1.0;
  FinalCriterion final_criterion = FinalCriterion::MaxQ;
  // (The backup rule is the planner's second template argument: planner/backups.h.)
  // ExpectedBackup: the leaf value is what some policy the agent can follow
  // earns from the node (for example: exploit the current belief forever), so
  // a node is worth at least that much however its tried actions look.
  bool leaf_is_lower_bound = false;
  // ExpectedBackup: when an action is first tried at a node, create all of
  // its observation children at once (the estimator enumerates them), so that
  // its value starts as the exact one-step expectation of the leaf values
  // instead of leaning on whichever observations were sampled first (a
  // partial expansion is biased upward once a max picks among actions).
  // Descending then follows the sampled observation into its child.
  bool expand_all_observations = false;
  // Action progressive widening: a new action is tried at node h while the
  // number tried is at most k_action * N(h)^alpha_action. Off: every action at once.
  bool enable_action_pw = true;
  double k_action = 10.0;
  double alpha_action = 0.5;
  // Observation progressive widening: a new observation is generated below
  // (h, a) while the number generated is at most k_observation * N(ha)^alpha_observation.
  double k_observation = 10.0;
  double alpha_observation = 0.5;
  // Merge a generated observation equal to an existing child into it
  // (for discrete observations), and never try the same action twice at a node.
  bool check_repeat_obs = true;
  bool check_repeat_act = true;
  // POMCP's descent (Silver and Veness 2010) instead of POMCPOW's: when the
  // generated observation already has a child below (h, a), continue into that
  // child from the generated state and reward. POMCPOW instead draws a child by
  // generation count and then a particle of its belief by weight, which it
  // must do when widening sends a simulation into a child whose observation
  // was not the one generated; for a generated observation the generated state
  // already is a draw from that child's belief, so both descents estimate the
  // same values (tests/planner compares them with exact ones). Following is
  // cheaper (no child or particle draw, and no particles at all when, as with
  // pomcp_options(), every observation gets its own child), but it changes the
  // random draws, so the ATS policies keep POMCPOW's.
  bool follow_generated = false;
  // Value an existing node reached at the depth limit with the leaf estimator
  // instead of 0. POMCPOW.jl returns 0 there, which is harmless for rollouts
  // (a rollout of 0 steps is worth 0) but discards a value function's estimate
  // on every visit after the first.
  bool estimate_at_depth_limit = false;
  // Value and visit count of a new action node.
  double init_v = 0.0;
  int init_n = 0;
  // The action returned when search fails (no query could run, or an exception
  // escaped the model); -1 rethrows instead (POMCPOW.jl's ExceptionRethrow).
  int default_action = -1;
  // Keep the subtree below (action taken, observation received) for the next
  // plan() call instead of starting afresh.
  bool reuse_tree = false;
  // Memory budget: the tree is cleared before a search would let it hold more
  // than this many observation nodes (each also owns its particles), and a
  // search stops adding queries once it reaches the budget.
  std::size_t max_observation_nodes = 1'000'000;
  // Seed of the planner's one random stream.
  std::uint64_t seed = 0;
};

}  // namespace hublab::planner
