// How a policy is offered by name (the registry, registry/, lists one entry
// per policy): its name, a summary, and a function that reads its options and
// returns how to build it. Each policy's file defines its entry beside the
// policy, so adding a policy is that file plus one line in the registry.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "policy/policy.h"
#include "policy/policy_options.h"
#include "policy/step_work.h"
#include "scenario/scenario.h"

namespace hublab {

// A configured policy: builds one fresh policy per episode.
struct PolicyRecipe {
  std::function<std::unique_ptr<Policy>(const PolicyContext&)> make;
  Selection selection = Selection::Specific;  // the teacher-selection mode of the POMDP it acts in
  bool reads_truth = false;                   // a reference line that reads the true state
  // The most memory one instance can take over an episode of `steps` steps,
  // beyond the model and the agent's belief that every episode has (bytes; a
  // planner's tree, a policy's tables). Empty: a few bytes, not worth counting.
  std::function<double(int steps)> memory_bytes = {};
  // What one of its steps costs (policy/step_work.h, the cost model). Empty:
  // the agent's belief update alone (a policy that only reads the belief).
  std::function<StepWork()> step_work = {};
};

struct PolicyEntry {
  std::string name;
  std::string summary;
  // Reads every option with `options`' getters (unconditionally: the registry
  // lists a policy's options by calling this with none given), checks them
  // against `scenario`, and returns the recipe. Throws ScenarioError naming
  // the option.
  std::function<PolicyRecipe(PolicyOptions& options, const Scenario& scenario)> configure;
};

}  // namespace hublab
