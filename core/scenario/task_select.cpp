#include "scenario/task_select.h"

#include <algorithm>
#include <set>

#include "scenario/grid.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 19 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::vector<Task> select_tasks(const Scenario& scenario, const std::vector<std::string>& specs) {
  std::vector<Task> out;
  const HypothesisGrid grid(scenario);
  for (const auto& spec : specs) {
    if (spec == "all") {
      if (scenario.tasks.empty())
        throw ScenarioError("tasks", "the scenario lists no tasks: name a state index or add \"truth\"/\"tasks\"");
      out.insert(out.end(), scenario.tasks.begin(), scenario.tasks.end());
      continue;
    }
    const auto named = std::find_if(scenario.tasks.begin(), scenario.tasks.end(), [&](const Task& t) { return t.name == spec; });
    if (named != scenario.tasks.end()) {
      out.push_back(*named);
    } else if (all_digits(spec) && std::stoull(spec) >= 1) {
      out.push_back(grid.task_of(grid.state_from_index(std::stoull(spec)), spec));
    } else {
      throw ScenarioError("tasks", "\"" + spec + "\" is neither \"all\", a task of the scenario, nor a state index >= 1");
    }
  }
  if (out.empty()) throw ScenarioError("tasks", "no task selected");
  std::set<std::string> names;
  for (const auto& t : out)
    if (!names.insert(t.name).second) throw ScenarioError("tasks", "task \"" + t.name + "\" selected twice");
  return out;
}

}  // namespace hublab
