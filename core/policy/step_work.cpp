#include "policy/step_work.h"

#include <algorithm>
#include <cmath>

#include "belief/history_posteriors.h"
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

double query_action_outcomes(const GridCounts& g, bool general, bool chosen_pairs) {
  return 2.0 * (chosen_pairs ? 1.0 : g.pairs) * (general ? g.teachers : 1.0);
}

AnswerWork answer_work(const Scenario& sc, double outcomes, QuerySummaries summaries) {
  const QueryMarginals plan(sc);
  if (plan.used(summaries, outcomes)) return {plan.child_work(), plan.summary_work()};
  return {answer_posterior_visits(grid_counts(sc)), 0.0};
}

AnswerWork lookahead_answer_work(const Scenario& sc) {
  return answer_work(sc, query_action_outcomes(grid_counts(sc), false, sc.query_choice == QueryChoice::Agent));
}

double lookahead_summary_bytes(const Scenario& sc) {
  return query_summary_bytes(sc, query_action_outcomes(grid_counts(sc), false, sc.query_choice == QueryChoice::Agent));
}

StepWork one_step_lookahead_work(const GridCounts& g, const AnswerWork& each_answer, bool best_arm_per_outcome) {
  StepWork w = belief_update_work(g);
  const double answers = 2.0 * g.pairs * g.teachers, pulls = g.arms * g.items;
  w.posterior_visits += answers * each_answer.per_outcome + pulls * pull_posterior_visits(g);
  w.summary_visits = each_answer.per_action;
  w.posteriors += answers + pulls;
  if (best_arm_per_outcome) {  // per outcome a copy of the belief (|H| + K D) updated on it, and its best arm
    w.posterior_visits += (answers + pulls) * (g.utility_vectors + g.arms * g.distributions) + answers * g.utility_vectors +
                          pulls * g.distributions;
    w.best_arm_calls = 1.0 + answers + pulls;
  }
  return w;
}

StepWork tree_search_work(const GridCounts& g, const AnswerWork& each_answer, double simulations, bool general, bool chosen_pairs,
                          bool expand_all, double seconds_per_simulation, double max_nodes) {
  StepWork w = belief_update_work(g);
  // The search's root: its exact posterior set from the belief (as an update: a copy and the means; a tree kept
  // from the last step is compacted instead, about as much), and the table its root particles are drawn from.
  w.posterior_visits += answer_posterior_visits(g) + g.utility_vectors;
  w.posteriors += 1.0;
  // HubModel's actions: the arms, then a query action per teacher (one for all under general selection), per pair
  // when the agent chooses them; its outcomes: both answers to its pair or to each of the profile's, from its
  // teacher or from each (general).
  const double query_actions = (general ? 1.0 : g.teachers) * (chosen_pairs ? g.pairs : 1.0);
  const double query_share = query_actions / (g.arms + query_actions);
  const double answers = expand_all ? query_action_outcomes(g, general, chosen_pairs) : 1.0;
  const double items = expand_all ? g.items : 1.0;
  // Not every simulation makes a new action node (some end at the depth limit, or where widening allows no new action).
  const double expansions = simulations * (expand_all ? kExpansionsPerSimulationExpandAll : kExpansionsPerSimulationSampled);
  double answer_nodes = expansions * query_share * answers, pull_nodes = expansions * (1.0 - query_share) * items;
  if (const double nodes = answer_nodes + pull_nodes; nodes > max_nodes) {  // the search stops at its node budget
    answer_nodes *= max_nodes / nodes;
    pull_nodes *= max_nodes / nodes;
    simulations *= max_nodes / nodes;
  }
  // Summaries (where used): the root's, and one per answer node whose subtree tries queries. Measured (a temporary
  // counter over the BM_Scale grids): 1-5 a step with the profile's many answers per query, whose answer nodes are
  // seldom expanded; ~200 with chosen pairs (two answers each, so the search goes on below them). Modelled: one
  // per query action's worth of answer nodes, times the chance 2 / outcomes that its answers are few enough to be
  // searched below.
  const double outcomes = query_action_outcomes(g, general, chosen_pairs);
  const double summaries = 1.0 + answer_nodes / outcomes * std::min(1.0, 2.0 / outcomes);
  w.posterior_visits += answer_nodes * each_answer.per_outcome + pull_nodes * pull_posterior_visits(g);
  w.summary_visits = summaries * each_answer.per_action;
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
                          w.summary_visits * kSecondsPerSummaryVisit +
                          w.best_arm_calls * best_arm_seconds + w.planner_seconds;
  return w.budget_seconds > 0.0 ? std::min(modelled, w.budget_seconds) : modelled;
}

}  // namespace hublab
