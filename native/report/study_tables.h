// The tables of the paper's side studies: the teacher-rationality study
// (section 4.2) and the query-complexity bounds (Theorems 3.2 and 3.3).
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "experiment/rationality_study.h"
#include "random/rng.h"
#include "scenario/scenario.h"

namespace hublab::cli {

// One row per setting: betas, steps, runs, answers per run, both estimators' MSE (Markdown).
void print_rationality_table(std::ostream& out, const std::vector<RationalityStudyResult>& results);

// Theorems 3.2 and 3.3 for each teacher, as printed and corrected, beside the
// exact and simulated quantiles (`trials` draws each, from `rng`), at
// confidence `kappa` and `r` correct answers (Markdown), and what to read in it.
void print_bounds_table(std::ostream& out, const Scenario& scenario, double kappa, int r, int trials, Rng& rng);

}  // namespace hublab::cli
