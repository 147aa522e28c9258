// The paper's numbers for its paper-recommendation experiment, recomputed from
// the authors' raw data (PROTOCOL.md section 3 and
// ../shared/paper/reference/ats-paper-summary.json; Freedman et al., "Active
// Teacher Selection for Reward Learning"). Printed beside ours, never used to
// compute anything.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "policy/policy_options.h"
#include "scenario/scenario.h"

namespace hublab::cli {

struct PaperNumbers {
  std::string row;            // the paper's algorithm
  double discounted = 0.0;    // mean discounted return
  double discounted_se = 0.0; // SE over the 20 task means (0: not reported)
  double return_over_max = 0.0;
  double best_arm_last100 = 0.0;
  double query_all = 0.0, query_first100 = 0.0;
};

// The paper row that a policy of ours reproduces on paper-recommendation, if any:
// random, random-arms, oracle, naive:T=50|100|200 with teacher 2 (the per-run
// figure; with pool=1,estimator=original the figure the paper logged).
std::optional<PaperNumbers> paper_numbers_for(const PolicySpec& spec);

// Whether the paper's figures describe this experiment: the paper-recommendation
// preset exactly (its teachers' betas and zero costs, its profile, discount and
// grid), its 20 tasks in order and its 1000 steps. A cost sweep's x2 folder, a
// prior:N task draw or a shorter episode has the preset's name but not the
// paper's figures: no "paper" column there.
bool paper_figures_apply(const Scenario& scenario, const std::vector<std::string>& tasks, int steps);

}  // namespace hublab::cli
