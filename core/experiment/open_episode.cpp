#include "experiment/open_episode.h"

#include "experiment/run_memory.h"
#include "experiment/series.h"
#include "scenario/scenario_error.h"
#include "scenario/task_select.h"

namespace hublab {
namespace {

Task task_of(const EpisodeRequest& r) {
  if (r.task.empty()) {
    if (r.scenario.tasks.empty()) throw ScenarioError(r.task_field, "the scenario lists no tasks: give a 1-based state index");
    return r.scenario.tasks.front();
  }
  try {
    return select_tasks(r.scenario, {r.task}, r.seed).front();
  } catch (const ScenarioError& e) {
    throw ScenarioError(r.task_field, e.reason());
  }
}

}  // namespace

OpenedEpisode open_episode(const EpisodeRequest& r) {
  const PolicyFactory factory(parse_policy_spec(r.policy), r.scenario);
  const Task task = task_of(r);
  const int steps = r.steps > 0 ? r.steps : r.scenario.steps;
  // Every front end that opens an episode records its steps through a SeriesLayout.
  check_run_memory(r.scenario, {&factory}, steps, 1, 0, r.limits, SeriesLayout::memory_bytes(grid_counts(r.scenario)));
  OpenedEpisode out;
  out.model = std::make_shared<const HubModel>(r.scenario, factory.selection());
  out.episode = std::make_unique<Episode>(out.model, factory, task, r.seed, r.run, steps, r.clock);
  return out;
}

}  // namespace hublab
