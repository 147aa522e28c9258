// Runs a list of episodes on several threads. Each episode's seeds come from
// (seed, task, run) alone, so the results do not depend on the job count or
// on which thread ran what.
#pragma once

#include <functional>
#include <vector>

#include "experiment/plan.h"
#include "registry/policy_registry.h"

namespace hublab::cli {

// Seconds on the monotonic clock: the clock policies get for time budgets.
double steady_seconds();

// Runs `todo` with `jobs` threads and calls `on_done` (serialised, from the
// worker threads) with each finished record. The first exception thrown by an
// episode stops the remaining work and is rethrown here; a signal
// (runner/interrupt.h) stops it too, and Interrupted is thrown once every
// thread has stopped.
void run_episodes(const ExperimentConfig& config, const std::vector<PolicyFactory>& factories,
                  const std::vector<EpisodeKey>& todo, int jobs, const std::function<void(const EpisodeRecord&)>& on_done);

}  // namespace hublab::cli
