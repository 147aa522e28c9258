// How much memory a run will take, known before it starts, so that a run that
// cannot fit is refused at once with the reason (not killed by the system, or
// stopped by std::bad_alloc, minutes later).
//
// The estimate adds what the run holds at its peak: the scenario as loaded and
// the shared model (belief_memory_bytes, with one episode's belief), and for
// each episode running at the same time its belief (episode_belief_bytes),
// its policy's working memory (PolicyRecipe::memory_bytes: a planner's tree
// at its largest) and its record's step codes. It is an upper bound by
// design, tight where memory matters: tests/native/cli_test.sh checks it
// against measured peak RSS (docs/RELIABILITY.md).
#pragma once

#include <vector>

#include "registry/policy_registry.h"
#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab {

// Bytes for `concurrent` episodes of `steps` steps at once, each of the most
// demanding of `policies`, with `stored_records` finished episodes' records
// kept for the summary (an experiment keeps them all).
// `front_end_bytes`: what the caller keeps besides, once (a trace's or session's
// SeriesLayout::memory_bytes).
double run_memory_bytes(const Scenario& scenario, const std::vector<const PolicyFactory*>& policies, int steps, int concurrent,
                        double stored_records = 0, double front_end_bytes = 0);

// Throws ScenarioError("policy", ...) naming the most demanding policy when
// run_memory_bytes exceeds the limit (the grid alone was checked on loading).
void check_run_memory(const Scenario& scenario, const std::vector<const PolicyFactory*>& policies, int steps, int concurrent,
                      double stored_records, const ValidationLimits& limits, double front_end_bytes = 0);

}  // namespace hublab
