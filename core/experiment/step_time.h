// A run's time per step before it starts: each policy's step by the cost
// model (policy/step_work.h, docs/PERFORMANCE.md "How large a HUB can I
// run"), and what a trace's row adds. What `hublab validate -p` prints.
#pragma once

#include <string>
#include <vector>

#include "registry/policy_registry.h"
#include "scenario/scenario.h"

namespace hublab {

struct StepTimeEstimate {
  std::string label;       // the policy as given ("ats-posterior:queries=250")
  double seconds = 0.0;    // its step on the reference machine (0 when unmodelled)
  bool budget = false;     // `seconds` is the policy's time budget, which stops its step before the work is done
  std::string unmodelled;  // non-empty: the option beyond the model, and no estimate
};

struct StepTimes {
  // One row's exact best-arm probabilities (a trace, a session), at the prior: an upper bound.
  double trace_seconds = 0.0;
  bool trace_refused = false;  // beyond kMaxSeriesStepWork: `run` and a session refuse the trace
  std::vector<StepTimeEstimate> policies;  // in the order given
};

// Builds the scenario's model and the value order a trace keeps (as `run`
// would) to count the best-arm work when that order fits its budget;
// everything else comes from counts.
StepTimes estimate_step_times(const Scenario& scenario, const std::vector<const PolicyFactory*>& policies);

}  // namespace hublab
