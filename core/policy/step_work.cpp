#include "policy/step_work.h"

#include <algorithm>
#include <cmath>

#include "belief/product_belief.h"

namespace hublab {

double answer_posterior_visits(const GridCounts& g) { return g.utility_vectors * (g.items + 1.0); }

double pull_posterior_visits(const GridCounts& g) { return g.distributions * (g.items + 1.0) + g.arms * g.items; }

StepWork belief_update_work(const GridCounts& g) {
  StepWork w;
  w.posterior_visits = answer_posterior_visits(g);
  w.posteriors = 1.0;
  return w;
}

StepWork one_step_lookahead_work(const GridCounts& g, bool best_arm_per_outcome) {
  StepWork w = belief_update_work(g);
  const double answers = 2.0 * g.pairs * g.teachers, pulls = g.arms * g.items;
  w.posterior_visits += answers * answer_posterior_visits(g) + pulls * pull_posterior_visits(g);
  w.posteriors += answers + pulls;
  if (best_arm_per_outcome) {  // per outcome a copy of the belief (|H| + K D) updated on it, and its best arm
    w.posterior_visits += (answers + pulls) * (g.utility_vectors + g.arms * g.distributions) + answers * g.utility_vectors +
                          pulls * g.distributions;
    w.best_arm_calls = 1.0 + answers + pulls;
  }
  return w;
}

StepWork tree_search_work(const GridCounts& g, double simulations, bool general, bool chosen_pairs, bool expand_all,
                          double seconds_per_simulation, double max_nodes) {
  StepWork w = belief_update_work(g);
  // HubModel's actions: the arms, then a query action per teacher (one for all under general selection), per pair
  // when the agent chooses them; its outcomes: both answers to its pair or to each of the profile's, from its
  // teacher or from each (general).
  const double teachers = general ? g.teachers : 1.0, pairs = chosen_pairs ? 1.0 : g.pairs;
  const double query_actions = (general ? 1.0 : g.teachers) * (chosen_pairs ? g.pairs : 1.0);
  const double query_share = query_actions / (g.arms + query_actions);
  const double answers = expand_all ? 2.0 * pairs * teachers : 1.0;
  const double items = expand_all ? g.items : 1.0;
  // Not every simulation makes a new action node (some end at the depth limit, or where widening allows no new action).
  const double expansions = simulations * (expand_all ? kExpansionsPerSimulationExpandAll : kExpansionsPerSimulationSampled);
  double answer_nodes = expansions * query_share * answers, pull_nodes = expansions * (1.0 - query_share) * items;
  if (const double nodes = answer_nodes + pull_nodes; nodes > max_nodes) {  // the search stops at its node budget
    answer_nodes *= max_nodes / nodes;
    pull_nodes *= max_nodes / nodes;
    simulations *= max_nodes / nodes;
  }
  w.posterior_visits += answer_nodes * answer_posterior_visits(g) + pull_nodes * pull_posterior_visits(g);
  w.posteriors += answer_nodes + pull_nodes;
  w.planner_seconds = simulations * seconds_per_simulation;
  return w;
}

namespace {
double best_arm_seconds(double vectors, double d, double steps, double groups, bool sorts) {
  const double sort = sorts ? vectors * d * std::log2(std::max(d, 2.0)) : 0.0;  // each call sorts each vector's values
  return (steps + sort) * kSecondsPerBestArmStep + groups * kSecondsPerBestArmGroup;
}
}  // namespace

double best_arm_reference_seconds(const HypothesisGrid& grid, const ValueOrder* order) {
  const double vectors = static_cast<double>(grid.num_plain_utility_vectors()), d = static_cast<double>(grid.num_distributions());
  return best_arm_seconds(vectors, d, ProductBelief::best_arm_probabilities_work(grid, order),
                          order ? static_cast<double>(order->num_groups()) : vectors * d, order == nullptr);
}

double unordered_best_arm_work(const GridCounts& g) { return g.utility_vectors / g.beta_profiles * g.distributions * g.arms * g.arms; }

double best_arm_reference_seconds_unordered(const GridCounts& g) {
  const double vectors = g.utility_vectors / g.beta_profiles;
  return best_arm_seconds(vectors, g.distributions, unordered_best_arm_work(g), vectors * g.distributions, true);
}

double reference_step_seconds(const StepWork& w, double best_arm_seconds) {
  const double modelled = w.posterior_visits * kSecondsPerPosteriorVisit + w.posteriors * kSecondsPerPosterior +
                          w.best_arm_calls * best_arm_seconds + w.planner_seconds;
  return w.budget_seconds > 0.0 ? std::min(modelled, w.budget_seconds) : modelled;
}

}  // namespace hublab
