// Checks that a Scenario describes a well-formed HUB before anything is built
// from it. Every problem is reported as a ScenarioError naming the field.
#pragma once

#include <cstdint>

#include "scenario/scenario.h"

namespace hublab {

struct ValidationLimits {
  // Upper bound on the memory the exact belief and its tables may take. The
  // native CLI defaults to 4 GiB (option --memory-limit); a browser page would
  // pass less.
  std::uint64_t memory_bytes = std::uint64_t(4) << 30;
  // Upper bound on the episode length.
  int max_steps = 10'000'000;
};

// Bytes held by the scenario's list of candidate distributions, the grid
// tables and the exact product belief of `scenario` (a double: sizes of
// absurd grids must not overflow). Policies add their own (a planner's tree).
double belief_memory_bytes(const Scenario& scenario);
// The same from the grid's counts alone, so that a grid too large is
// rejected before anything is built: |U| utility vectors, D distributions per
// arm, N items, K arms.
double belief_memory_bytes(double utility_vectors, double distributions, double items, double arms);
// Throws ScenarioError("grid", "the exact belief needs ..., more than the memory limit of ...").
void check_belief_memory(double bytes, const ValidationLimits& limits);

// Throws ScenarioError on the first problem found.
void validate_scenario(const Scenario& scenario, const ValidationLimits& limits = {});

}  // namespace hublab
