// Every per-episode metric an experiment reports, declared once: its name,
// what it means, and how it follows from one episode's outcome. The summary
// (experiment/summary.h) computes each for every episode and aggregates it by
// name; tables and reports read them by name. Adding a metric is one row of
// the table and, if it needs a new fact, a field of EpisodeOutcome.
#pragma once

#include <string_view>
#include <vector>

#include "experiment/episode.h"

namespace hublab {

// What one pass over an episode's step codes (and its record) establishes,
// with the true state of its task.
struct EpisodeOutcome {
  const EpisodeRecord& record;
  const std::vector<double>& true_utility;     // the task's utility vector
  const std::vector<double>& true_arm_values;  // each arm's true expected utility
  double best_value = 0.0;                     // the best arm's
  int steps = 0;
  int window = 0;  // the first and last this many steps (100, or fewer in a short episode)
  double discounted = 0.0;    // sum_{t=1}^{T} gamma^t r_t, r_t the expected reward of step t
  double undiscounted = 0.0;  // sum_t r_t
  double best_all = 0, best_first = 0, best_last = 0;     // steps that pulled a best arm: all, first and last window
  double query_all = 0, query_first = 0, query_last = 0;  // steps that asked a teacher
};

struct MetricSpec {
  const char* name;
  const char* meaning;
  // Paired differences between policies are reported for this metric.
  bool paired;
  // The episode's value; NaN where it is undefined (left out of the means).
  double (*value)(const EpisodeOutcome& outcome);
};

// The table, in the order tables print them.
const std::vector<MetricSpec>& metric_table();
// The index of metric `name`; throws std::out_of_range naming it when there is none.
std::size_t metric_index(std::string_view name);

}  // namespace hublab
