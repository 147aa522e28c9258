// Checks that a Scenario describes a well-formed HUB before anything is built
// from it. Every problem is reported as a ScenarioError naming the field.
#pragma once

#include <cstdint>
#include <string>

#include "scenario/scenario.h"

namespace hublab {

struct ValidationLimits {
  // The memory limits by default: natively (the CLI's --memory-limit) and in a
  // browser tab (the wasm module's sessions and scenario checks), which cannot
  // hold much more.
  static constexpr std::uint64_t kNativeMemoryBytes = std::uint64_t(4) << 30;
  static constexpr std::uint64_t kBrowserMemoryBytes = std::uint64_t(1) << 30;
  // The largest limit a user may ask for (1 TiB), in bytes and in MiB as options take it.
  static constexpr std::uint64_t kMaxMemoryBytes = std::uint64_t(1) << 40;
  static constexpr double kMaxMemoryMiB = static_cast<double>(kMaxMemoryBytes >> 20);
  // The longest episode (every front end's step options).
  static constexpr int kMaxSteps = 10'000'000;
  // Upper bound on the memory a run may take: the exact belief and its tables
  // when a scenario is loaded, the whole run's estimate when it starts.
  std::uint64_t memory_bytes = kNativeMemoryBytes;
  // Upper bound on the episode length.
  int max_steps = kMaxSteps;
};

// Bytes held by what any run of `scenario` needs: the scenario's own tables as
// loaded (its list of candidate distributions, an explicit arm prior), the
// model's copy and grid tables, and one exact product belief with the scratch
// of its summaries (a double: sizes of absurd grids must not overflow).
// Policies add their own (PolicyRecipe::memory_bytes: a planner's tree), and
// each further concurrent episode another belief (episode_belief_bytes).
double belief_memory_bytes(const Scenario& scenario);
// The same from the grid's counts alone, so that a grid too large is
// rejected before anything is built: |U| utility vectors, D distributions per
// arm, N items, K arms (all but the small tables the scenario version adds:
// explicit lists and priors, and the model's answer table).
double belief_memory_bytes(double utility_vectors, double distributions, double items, double arms);
// One episode's exact belief and the scratch its summaries use.
double episode_belief_bytes(double utility_vectors, double distributions, double items, double arms);
// Throws ScenarioError("grid", "the exact belief needs ..., more than the memory limit of ...").
void check_belief_memory(double bytes, const ValidationLimits& limits);
// Bytes a query profile of `pairs` ordered pairs can take in a run: the
// scenario's list and the model's pair probabilities (about 64 a pair), and the
// scenario as JSON, which every front end makes (a results file's header,
// `hublab show`, the module's scenario check: about 340 a pair); included in
// belief_memory_bytes. Items' "uniform" profile is N(N-1) pairs: 3,000 items
// make 9 M (3.4 GiB), which took the module to a 2.1 GB heap and an abort.
double query_profile_bytes(double pairs);
// Throws ScenarioError("query_profile", ...) when they exceed the limit.
void check_query_profile_memory(double pairs, const ValidationLimits& limits);
// "3.1 GiB", "12.5 MiB", "512 bytes".
std::string human_bytes(double bytes);
// "1.25 h", "2.5 min", "2.5 s", "73.2 ms", "41 us", "60.5 ns" (three significant digits).
std::string human_seconds(double seconds);

// Throws ScenarioError on the first problem found.
void validate_scenario(const Scenario& scenario, const ValidationLimits& limits = {});

}  // namespace hublab
