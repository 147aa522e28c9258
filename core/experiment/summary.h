// Everything an experiment reports, computed from its episode records alone.
//
// Per episode, from the step codes and the true state: the expected reward of
// each step r_t (the pulled arm's dot(u, d_k), or minus the query cost), the
// discounted return sum_{t=1}^{T} gamma^t r_t (the paper's convention, exponent
// from t = 1), the undiscounted return, return / max (undiscounted return over
// T times the best arm's value, when that value is positive), best-arm and
// query frequencies over all steps, the first 100 and the last 100, queries
// per teacher, and the L2 errors of the final utility and arm-value estimates.
//
// Aggregates: the mean over all episodes, the standard error over task means
// (se_task: sd of the per-task means / sqrt(number of tasks), the paper's
// "+-") and over episodes (se_episode). Paired differences compare two
// policies task by task: the mean and SE of the per-task mean differences.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiment/episode.h"
#include "scenario/scenario.h"

namespace hublab {

struct Stat {
  double mean = 0.0;
  double se_task = 0.0;
  double se_episode = 0.0;
  int n_tasks = 0;
  int n_episodes = 0;
  // The "+-" tables print: the SE over task means (the paper's), or, with one
  // task, where that is 0 by construction, the SE over its runs (episodes).
  double reported_se() const { return n_tasks > 1 ? se_task : se_episode; }
};

// What reported_se() is, for a table's caption.
inline const char* reported_se_name(std::size_t tasks) { return tasks > 1 ? "SE over task means" : "SE over runs (one task)"; }

struct Spread {
  double mean = 0.0, median = 0.0, q25 = 0.0, q75 = 0.0;
  int n = 0;
};

// Per-step curves stay bounded: an episode of T steps gets at most
// kMaxCurvePoints points, each the last `curve_bin_width(T)` steps (the last
// point may hold fewer). Up to kMaxCurvePoints steps that is one point per step.
constexpr int kMaxCurvePoints = 2000;
// ceil(T / kMaxCurvePoints), at least 1.
int curve_bin_width(int steps);

struct Curves {
  // Per point (one per step up to kMaxCurvePoints steps, else one per bin of
  // curve_bin_width(T) steps): the mean over episodes and over the bin's steps;
  // discounted_cumulative is the value at the bin's last step.
  std::vector<int> t;                         // the last step (1-based) of each point
  std::vector<double> expected_reward;
  std::vector<double> discounted_cumulative;  // sum_{s <= t} gamma^s r_s
  std::vector<double> best_arm;               // frequency of pulling a best arm
  std::vector<double> query;                  // frequency of querying
  std::vector<std::vector<double>> action;    // [code][t]: frequency of each step code
  // With some betas unknown (else empty): per teacher, the agents' mean
  // posterior probability of its true beta (empty for a known one), and the
  // share of the point's queries that went to the expert (the teacher of the
  // highest true beta; NaN without queries).
  std::vector<std::vector<double>> true_beta_probability;
  std::vector<double> expert_share;
};

struct PolicySummary {
  std::string label;
  int episodes = 0;
  std::vector<std::pair<std::string, Stat>> metrics;
  std::vector<double> teacher_share;     // fraction of all queries answered by each teacher
  std::vector<double> mean_queries;      // mean number of queries per episode, per teacher
  Spread utility_l2, arm_value_l2;
  std::vector<double> task_discounted;   // per task (in task order): mean discounted return
  Curves curves;
  const Stat& metric(const std::string& name) const;
};

struct PairedDifference {
  std::string a, b, metric;
  double mean = 0.0;  // mean over tasks of (task mean of a) - (task mean of b)
  double se = 0.0;
  int a_better = 0;   // tasks where a's mean is higher
  int n_tasks = 0;
};

struct ExperimentSummary {
  int steps = 0;
  double discount = 1.0;
  bool unknown_betas = false;  // some teacher's beta is hidden (the curves then hold the beta figures)
  int expert_teacher = -1;     // the teacher of the highest true beta (the lowest index on ties)
  std::vector<std::string> tasks;
  std::vector<PolicySummary> policies;
  std::vector<PairedDifference> paired;  // every pair of policies, discounted and undiscounted return
  const PolicySummary* find(const std::string& label) const;
};

// Summarises `records`, which must hold one record per (policy, task, run) for
// the given labels and tasks, each with `steps` codes. Throws
// std::invalid_argument on a record of an unknown policy or task.
ExperimentSummary summarize(const Scenario& scenario, const std::vector<Task>& tasks,
                            const std::vector<std::string>& policy_labels, int steps,
                            const std::vector<EpisodeRecord>& records);

nlohmann::json summary_to_json(const ExperimentSummary& summary, const Scenario& scenario);

// Mean and standard error helpers (sample sd with n - 1; 0 when n < 2).
double mean_of(const std::vector<double>& x);
double standard_error(const std::vector<double>& x);
// Linear-interpolation quantile (as numpy's default) of unsorted values.
double quantile(std::vector<double> x, double q);

}  // namespace hublab
