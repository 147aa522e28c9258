// The cost sweep of Appendix C as data and as a table, from the summaries of
// its experiments (one per multiplier of the teachers' costs), in memory:
// sweep.json (what report.html draws) and sweep.md.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "experiment/summary.h"
#include "scenario/scenario.h"

namespace hublab::cli {

struct CostSweep {
  const Scenario* scenario;                 // before the costs were set
  std::vector<double> multipliers;
  std::vector<double> base_costs;           // per teacher, before the multiplier
  std::vector<std::string> policies;        // in the table's order
  int runs = 0;
  std::vector<ExperimentSummary> summaries;  // one per multiplier, in order
};

// {"kind": "cost-sweep", scenario, multipliers, base_costs, policy_order, hublab_version, teachers, tasks, runs,
//  steps, policies: {label: {discounted_return, se, queries_per_episode, best_arm_frac, teacher_share}: one entry per multiplier}}
nlohmann::ordered_json sweep_json(const CostSweep& sweep);
// "x0.25": a multiplier as the table's columns and the sweep's folders name it.
std::string multiplier_label(double multiplier);
// Mean discounted return +- SE over tasks and queries per episode, a column per multiplier (Markdown).
void print_sweep_table(std::ostream& out, const CostSweep& sweep);

}  // namespace hublab::cli
