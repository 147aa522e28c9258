// An episode as a front end drives it: opened from a configuration (see
// session_config.h), stepped n at a time, and read back as named series, one
// row per time t = 0..t() (row 0 is the start: the prior, no action), so that
// a page can plot, scrub to any step and export without recomputing.
//
// It owns everything (scenario, model, world, belief, policy, history): no
// reference it hands out depends on an object the caller could free first.
// The history is kept as flat columns, a few dozen numbers per step for a
// small HUB (4 + 2N + sum of level counts + 3K + M doubles and 8 integers), and
// the policy's insight for the last kKeptInsights steps only, so a long
// episode's memory grows by little more than its series.
//
// Series (by name; width = numbers per row):
//   integers:  action, item, pair, label, teacher (-1 where not applicable),
//              code (EpisodeRecord::codes), belief_best_arm, tree_queries
//   doubles:   reward, expected_reward, discounted_return (sum of gamma^s
//              times the expected reward up to t), entropy (width 1);
//              mean_utility, utility_sd (width items); item_marginals (width
//              = the sum of the items' level counts, item-major);
//              arm_value_mean, arm_value_sd, arm_best_probability (width arms);
//              true_beta_probability (width teachers: the posterior probability
//              of each teacher's true beta, 1 when its beta is known)
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/session_config.h"
#include "belief/belief_summary.h"
#include "experiment/episode.h"

namespace hublab {

class EpisodeSession {
 public:
  // Throws ScenarioError naming the field on any bad input.
  explicit EpisodeSession(const SessionConfig& config);

  // Takes up to `n` more steps (fewer at the end); returns how many it took.
  int advance(int n);
  bool done() const { return episode_->done(); }
  int t() const { return episode_->t(); }
  int steps() const { return episode_->steps(); }

  // Every series name, integers first; whether a name is an integer series; its width.
  static const std::vector<std::string>& series_names();
  static bool is_integer_series(const std::string& name);
  int series_width(const std::string& name) const;
  // Rows [from, to) of a series, flattened row-major (to is clamped to t() + 1).
  // Throws ScenarioError (field "series") for an unknown name or a bad range.
  std::vector<double> double_series(const std::string& name, int from, int to) const;
  std::vector<int> integer_series(const std::string& name, int from, int to) const;

  // The episode's facts as JSON: scenario (as the file format), task, policy,
  // action names, the truth (utilities, arm values, best arm) and the steps.
  nlohmann::ordered_json info() const;
  // What the policy thought before the action of step t (1 <= t <= t(), and
  // among the last kKeptInsights steps).
  nlohmann::ordered_json insight(int t) const;
  // Steps [from, to) (1-based, to clamped to t() + 1) in words, for logs:
  // [{"t", "action", "action_name", "observation", "reward"}].
  nlohmann::ordered_json events(int from, int to) const;
  // Step t (1 <= t <= t()) as `hublab run -f jsonl` writes it.
  nlohmann::ordered_json step_json(int t) const;
  // The whole trace so far as `hublab run` writes it: CSV or JSON lines.
  std::string trace_text(const std::string& format) const;
  // The record so far, as an experiment's results file stores it.
  nlohmann::json record() const;

  const Episode& episode() const { return *episode_; }

  static constexpr int kKeptInsights = 10'000;

 private:
  // A named series: `width` numbers per row, rows t = 0..t().
  template <class T>
  struct Column {
    std::string name;
    int width = 1;
    std::vector<T> data;
  };
  void check_step(int t, const char* what) const;
  void remember(const StepTrace* step);  // appends the row of the current t (null: the start)
  StepTrace step_at(int t) const;
  BeliefSummary belief_at(int t) const;
  const Column<int>* integer_column(const std::string& name) const;
  const Column<double>* double_column(const std::string& name) const;
  template <class T>
  static std::vector<T> rows(const Column<T>& column, int from, int to);

  std::shared_ptr<const HubModel> model_;
  std::string policy_label_;
  std::unique_ptr<Episode> episode_;
  std::vector<Column<int>> integers_;    // in kIntegerSeries order
  std::vector<Column<double>> doubles_;  // in kDoubleSeries order
  std::vector<int> true_beta_levels_;    // per teacher: its true beta's index among the betas weighed
  std::vector<PolicyInsight> insights_;  // ring of the last kKeptInsights decisions, by t % kKeptInsights
  double gamma_t_ = 1.0;
};

}  // namespace hublab
