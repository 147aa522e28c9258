#include "cli/episode_request.h"

#include "cli/scenario_source.h"

namespace hublab::cli {

EpisodeRequest episode_request(const EpisodeArgs& a) {
  EpisodeRequest r;
  r.limits = limits_from(a.memory_limit);
  r.scenario = load_scenario(a.scenario, r.limits);
  r.task = a.task;
  r.task_field = "--task";
  r.policy = a.policy;
  r.seed = a.seed;
  r.run = a.run;
  r.steps = a.steps;
  return r;
}

}  // namespace hublab::cli
