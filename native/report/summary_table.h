// The printed table of an experiment: one row per policy, with the paper's
// figure beside ours where the scenario is the paper's.
#pragma once

#include <ostream>

#include "experiment/summary.h"

namespace hublab::cli {

void print_summary_table(std::ostream& out, const ExperimentSummary& summary, const Scenario& scenario);

}  // namespace hublab::cli
