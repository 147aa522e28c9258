// Choosing the simulated worlds of a run or an experiment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

// Resolves task specifications against a scenario:
//   "all"        every task the scenario lists (an error if it lists none);
//   a task name  that task;
//   an integer   the grid state of that 1-based index, decoded as the paper's
//                code did (HypothesisGrid::state_from_index), named by the integer;
//   "prior:N"    N distinct states drawn from the scenario's prior (its utility
//                and arm weights; the teachers' betas are their true ones), each
//                named by its state index so that `-t INDEX` runs it alone. The
//                draws use `seed` (an experiment passes its master seed). A state
//                drawn again is drawn anew, so on a grid much larger than N this is
//                N independent draws from the prior; N may not exceed the states
//                of positive prior probability. prior:M for M < N draws the first
//                M of prior:N's tasks (same seed), so a larger sample extends a smaller.
// Throws ScenarioError (field "tasks") for anything else or for duplicates.
std::vector<Task> select_tasks(const Scenario& scenario, const std::vector<std::string>& specs, std::uint64_t seed = 1);

}  // namespace hublab
