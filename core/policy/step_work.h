// What one step of a policy costs: the counts of the inner loops that dominate
// it, and those counts turned into time on the reference machine, so that a
// run is timed before it starts (`hublab validate FILE -p POLICY`).
//
// The cost model (docs/PERFORMANCE.md, "How large a HUB can I run"). With
// |H| the hypotheses (utility vectors times beta profiles), N items, K arms,
// D distributions per arm, P the pairs a query can ask and T the teachers:
//
//   an exact posterior after an answer   |H| (N + 1) element visits (its weights, then N means)
//   an exact posterior after a pull      D (N + 1) + K N
//   exact best-arm probabilities         |U| D K + G K^2 steps and G tie groups (ProductBelief::
//                                        best_arm_probabilities_work; each group also forms a polynomial)
//   a planner's simulation               a per-planner constant (descent, rollout), posteriors aside
//
// Each policy counts what it does per step (its PolicyRecipe::step_work):
// myopic and kg derive one posterior per outcome of every action (2 P T
// after answers, K N after pulls); ids also sorts out the best arm after each;
// a tree planner of Q simulations tries a new action in most simulations
// (kExpansionsPerSimulation*) and creates one node for it (sampled backups)
// or, with every observation expanded at once (expected backups), one per
// outcome, the action a query about as often as queries are among the actions. The time per unit was
// measured on the reference machine (2-core AMD EPYC at 2.1 GHz, GCC 12 -O2)
// by hublab_bench's BM_Scale* (each prints the model's figure beside the
// measured one). Counts are exact for the one-step policies and within
// about 30% for the planners on the grids measured.
#pragma once

#include <string>

#include "belief/value_order.h"
#include "scenario/scenario.h"

namespace hublab {

struct StepWork {
  double posterior_visits = 0;  // element visits deriving exact posteriors (sizes above)
  double posteriors = 0;        // how many posteriors those were (each has a fixed cost too)
  double best_arm_calls = 0;    // exact best-arm probabilities computed
  double planner_seconds = 0;   // a planner's own work beyond those, on the reference machine
  // A wall-clock budget per step, when the policy has one: then the step takes that long.
  double budget_seconds = 0;
  // Non-empty: the options that make the step's cost beyond this model (the
  // estimate is left out rather than wrong), e.g. "repeat".
  std::string unmodelled;
};

// Element visits of one posterior after a query answer, and after an arm pull.
double answer_posterior_visits(const GridCounts& g);
double pull_posterior_visits(const GridCounts& g);

// The agent's own belief update: one posterior (an answer's, the larger).
StepWork belief_update_work(const GridCounts& g);

// A one-step lookahead over every action (myopic, kg, ids): one posterior per
// outcome (2 P T after answers, K N after pulls), plus the belief update;
// `best_arm_per_outcome` adds best-arm probabilities for the belief and each outcome (ids).
StepWork one_step_lookahead_work(const GridCounts& g, bool best_arm_per_outcome);

// A tree search of `simulations` simulations over HubModel's actions
// (`general`: one query action whose outcomes range over every teacher;
// `chosen_pairs`: a query action per teacher and pair). `expand_all`: every
// outcome of a new action expanded at once (expected backups); else one node
// per simulation. `seconds_per_simulation`: the planner's own cost per
// simulation on the reference machine.
StepWork tree_search_work(const GridCounts& g, double simulations, bool general, bool chosen_pairs, bool expand_all,
                          double seconds_per_simulation);

// One exact best-arm computation on `grid` at the prior, on the reference
// machine, with `order` kept (null: sorted per call, every value its own
// group). Less once the belief rules arms out (their groups are skipped).
double best_arm_reference_seconds(const HypothesisGrid& grid, const ValueOrder* order);

// The step's time on the reference machine, with `best_arm_seconds` what one
// best-arm computation takes (best_arm_reference_seconds).
double reference_step_seconds(const StepWork& w, double best_arm_seconds);

// The reference machine's time per unit (measured: docs/PERFORMANCE.md).
inline constexpr double kSecondsPerPosteriorVisit = 0.19e-9;
inline constexpr double kSecondsPerPosterior = 40e-9;
inline constexpr double kSecondsPerBestArmStep = 0.5e-9;
inline constexpr double kSecondsPerBestArmGroup = 85e-9;
// New action nodes per simulation of ATS's searches (measured over the BM_Scale grids: 0.55-0.86 with every
// observation expanded, expected backups; 0.71-0.99 with sampled ones).
inline constexpr double kExpansionsPerSimulationExpandAll = 0.6;
inline constexpr double kExpansionsPerSimulationSampled = 0.8;

}  // namespace hublab
