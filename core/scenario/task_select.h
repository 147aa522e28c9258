// Choosing the simulated worlds of a run or an experiment.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

// Resolves task specifications against a scenario:
//   "all"        every task the scenario lists (an error if it lists none);
//   a task name  that task;
//   an integer   the grid state of that 1-based index, decoded as the paper's
//                code did (HypothesisGrid::state_from_index), named by the integer.
// Throws ScenarioError (field "tasks") for anything else or for duplicates.
std::vector<Task> select_tasks(const Scenario& scenario, const std::vector<std::string>& specs);

}  // namespace hublab
