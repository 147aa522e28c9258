// The printed table of an experiment: one row per policy, with the paper's
// figure beside ours where the scenario is the paper's.
#pragma once

#include <ostream>

#include "experiment/summary.h"
#include "report/table.h"

namespace hublab::cli {

// The table, the paper's matching rows, and paired differences by task
// against the first ats-posterior policy (or the first policy).
void print_summary_table(std::ostream& out, const ExperimentSummary& summary, const Scenario& scenario,
                         TableFormat format = TableFormat::Text);

}  // namespace hublab::cli
