// The paper's teacher-rationality experiment (section 4.2) and our comparison
// of estimators on the same episodes.
//
// Each run draws a world uniformly from the grid (its own seed), plays the
// `random` policy (arms and teachers uniformly) for `steps` steps, counts the
// teachers' answers, and estimates every teacher's beta twice:
//   - the paper's estimator (estimation/rationality.h), scaled so that the
//     largest is 1, scored against the true betas over the largest true beta;
//   - the rationality posterior on `candidates`, scored by its posterior means
//     in absolute terms, and scaled like the paper's for a like-for-like score.
// Scores are mean squared errors over teachers, averaged over runs with
// their standard errors. A run where the paper's estimator is undefined (no
// answers, a tied vote, a teacher never asked the chosen pair) is counted
// apart, with its first reason, and left out of that estimator's mean.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace hublab {

struct RationalityStudySettings {
  std::vector<double> betas{0.01, 1.0};  // the teachers' true betas (section 4.2's)
  int steps = 1000;
  int runs = 100;
  std::uint64_t seed = 1;
  // Candidate betas of the posterior: 0 and 24 values log-spaced over
  // [0.001, 100] (neither of the paper's betas is on it), uniform prior.
  std::vector<double> candidates = default_rationality_candidates();
  static std::vector<double> default_rationality_candidates();
};

// The paper's HUB for this experiment (PROTOCOL.md section 4): the
// paper-recommendation items and arms, each item's utility one of 0, 2, ..,
// 10, teachers of the given betas at no cost.
Scenario rationality_study_scenario(const std::vector<double>& betas);

struct MeanAndError {
  double mean = 0.0, se = 0.0;
  int n = 0;
};

struct RationalityStudyResult {
  RationalityStudySettings settings;
  MeanAndError paper_scaled;       // the paper's estimator, scaled (its figure: MSE 0.061)
  // The same, split by whether the chosen pair's two items have equal true utility.
  MeanAndError paper_scaled_tied_pair, paper_scaled_untied_pair;
  MeanAndError posterior_scaled;   // posterior means, scaled the same way, same runs as paper_scaled
  MeanAndError posterior_all_scaled;  // posterior means, scaled, every run
  MeanAndError posterior_absolute; // posterior means against the true betas, every run
  int paper_undefined = 0;
  std::map<std::string, int> undefined_reasons;
  double mean_queries = 0.0;       // answers per run
};

RationalityStudyResult run_rationality_study(const RationalityStudySettings& settings);

nlohmann::ordered_json rationality_study_to_json(const RationalityStudyResult& result);

}  // namespace hublab
