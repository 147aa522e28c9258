// The unknown-teachers study (`hublab experiment SCENARIO --suite
// unknown-teachers`): the same experiment in four variants, betas known or
// hidden among candidates, questions drawn from the query profile or chosen
// by the agent, on the same tasks and seeds, so that every difference
// between variants is paired by task. This file turns the four summaries
// into the study's data (study.json, which report.html draws) and its table.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "experiment/summary.h"
#include "scenario/scenario.h"

namespace hublab::cli {

struct TeacherStudyVariant {
  std::string name;      // "known-profile", "hidden-profile", "known-agent", "hidden-agent"
  bool hidden = false;   // betas hidden among the candidates
  bool chosen = false;   // the agent chooses the questions
  ExperimentSummary summary;
};

struct TeacherStudy {
  const Scenario* scenario;            // as given (betas known, profile questions)
  std::vector<double> candidates;      // the hidden betas' candidates
  std::vector<std::string> policies;   // in the table's order
  int runs = 0;
  std::vector<TeacherStudyVariant> variants;  // in the order above
  std::string reference = "ats-posterior";    // the known-beta, profile policy returns are compared with
};

// The study's four variants, in order: name, hidden, chosen.
std::vector<TeacherStudyVariant> teacher_study_variants();

// {"kind": "unknown-teachers", scenario, candidates, teachers, expert_teacher, policy_order, runs, tasks, steps,
//  variants: [{name, hidden, chosen, policies: {label: {discounted_return, se, ratio_to_reference, queries_per_episode,
//  expert_share, expert_share_after_100, true_beta_probability_final, curves (hidden variants): {t, expert_share_so_far, true_beta_probability}}}}],
//  paired: [{policy, a, b, mean, se, a_better, n_tasks}]}
nlohmann::ordered_json teacher_study_json(const TeacherStudy& study);
// Each policy's return in each variant (and as a share of the reference's
// known-beta, profile return), its queries and its expert's share, then the
// paired differences by task: hidden - known, chosen - profile (Markdown).
void print_teacher_study_table(std::ostream& out, const TeacherStudy& study);

}  // namespace hublab::cli
