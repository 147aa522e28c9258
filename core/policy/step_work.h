// What one step of a policy costs: the counts of the inner loops that dominate
// it, and those counts turned into time on the reference machine, so that a
// run is timed before it starts (`hublab validate FILE -p POLICY`).
//
// The cost model (docs/PERFORMANCE.md, "How large a HUB can I run"). With
// |H| the hypotheses (utility vectors times beta profiles), N items, K arms,
// D distributions per arm, P the pairs a query can ask and T the teachers:
//
//   an exact posterior after an answer   |H| (N + 1) element visits (its weights, then N means), or on
//                                        large grids (belief/query_marginals.h) (N + 1) |A| per answer and
//                                        a summary of the parent's weights, a few |H|, per query action
//   an exact posterior after a pull      D (N + 1) + K N
//   exact best-arm probabilities         |U| D K + G K^2 steps and G tie groups with the value order kept
//                                        (ProductBelief::best_arm_probabilities_work; each group also forms
//                                        a polynomial); without it |U| D K^2 and a sort, every value a group
//   a planner's simulation               a per-planner constant (descent, rollout), posteriors aside
//
// Each policy counts what it does per step (its PolicyRecipe::step_work):
// myopic and kg derive one posterior per outcome of every action (2 P T
// after answers, K N after pulls), KG(*) (kg:repeat > 1) also each action's
// repeated observations (RepeatedQueries::step_work); ids also updates a copy of the belief and
// computes the best-arm probabilities after each; a tree planner of Q
// simulations creates about one new node per simulation (sampled backups,
// kExpansionsPerSimulationSampled) or tries a new action in most simulations
// and creates a node per outcome of it (expected backups with every
// observation expanded, kExpansionsPerSimulationExpandAll), the action a
// query about as often as queries are among the actions, and stops at its
// node budget (max_nodes). The time per unit was measured on the reference
// machine (2-core AMD EPYC at 2.1 GHz, GCC 12 -O2) by hublab_bench's
// BM_Scale* (each prints the model's figure beside the measured one), with
// the planners at their default depth, discount and reuse. From 1,024
// hypotheses up the model was within -30% .. +52% of every measured step
// (2026-12-22, after answers from marginals made most steps a millisecond).
#pragma once

#include <string>

#include "belief/query_marginals.h"
#include "belief/value_order.h"
#include "scenario/scenario.h"

namespace hublab {

struct StepWork {
  double posterior_visits = 0;  // element visits deriving exact posteriors (sizes above)
  double posteriors = 0;        // how many posteriors those were (each has a fixed cost too)
  double summary_visits = 0;    // element visits computing summaries of query outcomes (belief/query_marginals.h)
  double best_arm_calls = 0;    // exact best-arm probabilities computed
  double planner_seconds = 0;   // a planner's own work beyond those, on the reference machine
  // A wall-clock budget per step, when the policy has one: the step stops there if not done before.
  double budget_seconds = 0;
  // Non-empty: the options that make the step's cost beyond this model (the
  // estimate is left out rather than wrong), e.g. "repeats".
  std::string unmodelled;
};

// Element visits of one posterior after a query answer, and after an arm pull.
double answer_posterior_visits(const GridCounts& g);
double pull_posterior_visits(const GridCounts& g);

// The agent's own belief update: one posterior (an answer's, the larger).
StepWork belief_update_work(const GridCounts& g);

// The outcomes of one of HubModel's query actions: both answers to its pair
// (`chosen_pairs`) or to each of the profile's, from its teacher or from each
// (`general`).
double query_action_outcomes(const GridCounts& g, bool general, bool chosen_pairs);

// What the posteriors of a query action's outcomes cost, in element visits:
// per outcome, and once per action for the summary of the parent's weights
// when HistoryPosteriors uses one (belief/query_marginals.h; else 0).
struct AnswerWork {
  double per_outcome = 0;
  double per_action = 0;
};
// For `sc`'s grid, query actions of `outcomes` outcomes, and the policy's choice of summaries.
AnswerWork answer_work(const Scenario& sc, double outcomes, QuerySummaries summaries = QuerySummaries::Auto);

// answer_work for a one-step lookahead's HistoryPosteriors (specific selection, the scenario's query choice).
AnswerWork lookahead_answer_work(const Scenario& sc);

// query_summary_bytes for a one-step lookahead's HistoryPosteriors (as lookahead_answer_work).
double lookahead_summary_bytes(const Scenario& sc);

// A one-step lookahead over every action (myopic, kg, ids): one posterior per
// outcome (2 P T after answers, K N after pulls; the answers' as `answers`
// says, one summary for all), plus the belief update;
// `best_arm_per_outcome` adds, for each outcome, a belief updated on it and
// its best-arm probabilities, and those of the belief (ids).
StepWork one_step_lookahead_work(const GridCounts& g, const AnswerWork& answers, bool best_arm_per_outcome);

// A tree search of `simulations` simulations over HubModel's actions
// (`general`: one query action whose outcomes range over every teacher;
// `chosen_pairs`: a query action per teacher and pair). `expand_all`: every
// outcome of a new action expanded at once (expected backups); else one node
// per simulation. `seconds_per_simulation`: the planner's own cost per
// simulation on the reference machine. `max_nodes`: the search stops once it
// has made that many observation nodes. `answers`: the answers' posteriors'
// cost (answer_work); summaries counted for the root and, per query action's
// worth of answer nodes, 2 / (its outcomes) (the chance its answers are few
// enough to be searched below), in both expansion modes.
StepWork tree_search_work(const GridCounts& g, const AnswerWork& answers, double simulations, bool general, bool chosen_pairs,
                          bool expand_all, double seconds_per_simulation, double max_nodes);

// One exact best-arm computation on `grid` at the prior, on the reference
// machine, with `order` kept (null: each call sorts, every value its own
// group). Less once the belief rules arms out (their groups are skipped).
double best_arm_reference_seconds(const HypothesisGrid& grid, const ValueOrder* order);
// The same without the grid, for a grid whose order is not kept (every value its own group), and
// that computation's inner steps (ProductBelief::best_arm_probabilities_work without an order: |U| D K^2).
double best_arm_reference_seconds_unordered(const GridCounts& g);
double unordered_best_arm_work(const GridCounts& g);

// The step's time on the reference machine, with `best_arm_seconds` what one
// best-arm computation takes (best_arm_reference_seconds); at most a budget.
double reference_step_seconds(const StepWork& w, double best_arm_seconds);

// The reference machine's time per unit (measured: docs/PERFORMANCE.md).
inline constexpr double kSecondsPerPosteriorVisit = 0.19e-9;
inline constexpr double kSecondsPerPosterior = 40e-9;
inline constexpr double kSecondsPerSummaryVisit = 0.4e-9;  // its passes sum one axis out at a time, in short runs
inline constexpr double kSecondsPerBestArmStep = 0.5e-9;
inline constexpr double kSecondsPerBestArmGroup = 10e-9;
// ATS's searches per simulation (measured over the BM_Scale grids): new actions, each expanded into all its
// outcomes (expected backups: 0.55-0.86), and new observation nodes (sampled backups: 0.71-0.99).
inline constexpr double kExpansionsPerSimulationExpandAll = 0.6;
inline constexpr double kExpansionsPerSimulationSampled = 0.8;

}  // namespace hublab
